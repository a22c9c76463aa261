//! One shard of a study's points: the way past one machine without a scheduler of our own
//! (`docs/scale-out.md`, "Shards").

/// Shard `k` of `n` (1-based, `1 <= k <= n`): the grid points whose 0-based index `i` has
/// `i mod n == k - 1`. The `n` shards are disjoint and together cover the grid; interleaving
/// spreads slow and fast regions of the map evenly over them. Parsed from `K/N`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    k: usize,
    n: usize,
}

impl Shard {
    /// Shard `k` of `n`; `None` unless `1 <= k <= n`.
    pub fn new(k: usize, n: usize) -> Option<Self> {
        (1..=n).contains(&k).then_some(Self { k, n })
    }

    /// Whether grid index `i` (0-based) belongs to this shard.
    pub fn contains(self, i: usize) -> bool {
        i % self.n == self.k - 1
    }

    /// The items of this shard, in their order.
    pub fn select<T>(self, items: Vec<T>) -> Vec<T> {
        items
            .into_iter()
            .enumerate()
            .filter_map(|(i, x)| self.contains(i).then_some(x))
            .collect()
    }
}

impl std::str::FromStr for Shard {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        let (k, n) = s
            .split_once('/')
            .ok_or_else(|| format!("`{s}` is not K/N (e.g. 2/8: the second of 8 shards)"))?;
        let whole = |what: &str, v: &str| {
            v.trim()
                .parse::<usize>()
                .map_err(|_| format!("`{s}`: {what} `{v}` is not a whole number"))
        };
        let (k, n) = (whole("K", k)?, whole("N", n)?);
        if n == 0 {
            return Err(format!("`{s}`: N must be at least 1"));
        }
        Shard::new(k, n).ok_or_else(|| format!("`{s}`: K must be between 1 and N = {n}"))
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_grid_in_interleaved_slices() {
        let points = crate::bha::sweep::grid(&[1.0, 2.0, 3.0], &[10.0, 20.0]);
        assert_eq!(points[1], (2.0, 10.0));
        assert_eq!(points[3], (1.0, 20.0));
        let shards: Vec<Vec<usize>> = (1..=4)
            .map(|k| Shard::new(k, 4).unwrap().select((0..6).collect()))
            .collect();
        assert_eq!(shards, [vec![0, 4], vec![1, 5], vec![2], vec![3]]);
        assert_eq!("3/4".parse::<Shard>().unwrap(), Shard::new(3, 4).unwrap());
        assert_eq!(Shard::new(1, 1).unwrap().select(vec![7, 8]), [7, 8]);
    }

    #[test]
    fn bad_shards_say_why() {
        for (s, why) in [
            ("0/3", "between 1 and N = 3"),
            ("4/3", "between 1 and N = 3"),
            ("1/0", "at least 1"),
            ("3", "not K/N"),
            ("a/3", "K `a`"),
            ("1/-2", "N `-2`"),
        ] {
            let e = s.parse::<Shard>().unwrap_err();
            assert!(e.contains(why), "{s}: {e}");
        }
    }
}
