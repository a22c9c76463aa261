"""rackdrill: rack-and-pinion rig and drillstring dynamics (Python bindings).

The functions are the CLI's commands, computed by the same Rust functions:

- ``run(scenario_path, model="analytical", *, fidelity="ideal", coupling=None, duration=None,
  allow_large=False)``
  is ``rackdrill run SCENARIO --json`` plus the time series as numpy arrays;
- ``validate(case="all")`` is ``rackdrill validate --case CASE --json``;
- ``torque_drag(survey, string, mu=None, *, wob=0.0, tob=0.0, formulation="johancsik",
  depth_unit=None, profile=None)`` is ``rackdrill torque-drag --json`` with the stations as
  numpy columns;
- ``sweep(scenario_path, grid=None, client=None, *, points=None, model="analytical", ...)`` is
  ``rackdrill sweep`` (a design study over any scenario keys), run on this machine's cores or,
  given a ``dask.distributed.Client``, as Dask tasks on its workers; the rows and one numpy
  array per column.

Names and units (SI; degrees for inclination and azimuth) are the JSON's; ``docs/python.md``
gives each result's shape. Errors raise :class:`InputError` (the CLI exits 2) or
:class:`RunError` (the CLI exits 1).
"""


class Error(Exception):
    """A rackdrill error. ``str(e)`` is the CLI's message; ``file`` (str or None), ``key``
    (the dotted key, ``line N`` of a survey CSV, ``station N (md X m): field`` of a WITSML
    file, or None) and ``reason`` take it apart; ``exit_code`` is the CLI's."""

    def __init__(self, message, file=None, key=None, reason=None, exit_code=1):
        super().__init__(message)
        self.file = file
        self.key = key
        self.reason = message if reason is None else reason
        self.exit_code = exit_code


class InputError(Error, ValueError):
    """Bad input: a file that cannot be read or a key, line or argument that is rejected."""


class RunError(Error, RuntimeError):
    """A run that failed: a model that went unstable, an output that cannot be written."""


# The native module raises the classes above, so it is imported after them.
from ._rackdrill import run, run_study, study_design, torque_drag, validate  # noqa: E402


def _specs(grid):
    """``grid`` ({KEY: (min, max, n) | [values] | "MIN:MAX:N"}) as the CLI's ``--set`` specs,
    in the dict's order (the first key outermost). Python's ``repr`` of a float is the
    shortest text that reads back as the same float, as the CLI writes numbers."""
    specs = []
    for key, spec in (grid or {}).items():
        if isinstance(spec, str):
            specs.append((key, spec))
        elif isinstance(spec, tuple) and len(spec) == 3:
            lo, hi, n = spec
            specs.append((key, f"{float(lo)!r}:{float(hi)!r}:{int(n)}"))
        elif isinstance(spec, (list, tuple)):
            specs.append((key, ",".join(v if isinstance(v, str) else repr(v) for v in spec)))
        else:
            raise InputError(f"grid: {key}: expected (min, max, n), a list of values or "
                             f"'MIN:MAX:N', got {spec!r}", key="grid",
                             reason=f"{key}: {spec!r} is not a range or a list", exit_code=2)
    return specs


def _dask_task(indices, scenario_path, specs, options):
    """One Dask task: the points ``indices`` on one thread of the worker (the worker's own
    threads run other tasks), imported by reference on the worker."""
    return run_study(scenario_path, specs, indices, threads=1, **options)


def sweep(scenario_path, grid=None, client=None, *, points=None, model="analytical",
          fidelity="ideal", coupling=None, duration=None, metrics=None, allow_large=False,
          shard=None, chunk=1, progress=None):
    """A design study: the scenario run at every point of ``grid`` (``{KEY: (min, max, n)}``,
    ``{KEY: [values]}`` or ``{KEY: "MIN:MAX:N"}``, the first key outermost) or of the CSV
    ``points``, as ``rackdrill sweep`` runs it (``docs/python.md``, ``docs/scale-out.md``).

    ``client=None`` runs the points on this process's threads (all cores); a
    ``dask.distributed.Client`` runs them as Dask tasks of ``chunk`` points each, every task
    on one thread of its worker. ``shard="K/N"`` keeps the points whose index ``i`` has
    ``i % N == K - 1``. ``progress(done, total)`` is called as points finish (as tasks finish
    on Dask); pass ``dask.distributed.progress`` yourself for Dask's bar.

    Returns ``{"keys", "metrics", "units", "rows", "columns"}``: ``rows`` one dict per point in
    point order (``point``, each key, each metric (None where missing), ``error``); ``columns``
    the same as one numpy array per number column (NaN where missing) and lists for the
    others.
    """
    specs = _specs(grid)
    scenario_path = str(scenario_path)
    points = None if points is None else str(points)
    keys, values, indices = study_design(scenario_path, specs, points,
                                         None if shard is None else str(shard))
    options = dict(points=points, model=model, fidelity=fidelity, coupling=coupling,
                   duration=duration, metrics=metrics, allow_large=allow_large)
    if client is None:
        rows = run_study(scenario_path, specs, indices, progress=progress, **options)
    else:
        from dask.distributed import as_completed

        chunk = max(1, int(chunk))
        tasks = [indices[i:i + chunk] for i in range(0, len(indices), chunk)]
        futures = client.map(_dask_task, tasks, scenario_path=scenario_path, specs=specs,
                             options=options, pure=False)
        rows, done = [], 0
        for future in as_completed(futures):
            rows.extend(future.result())
            done += 1
            if progress is not None:
                progress(done, len(futures))
        rows.sort(key=lambda r: r["point"])
    return _table(keys, values, rows)


def _table(keys, values, rows):
    """The rows of ``run_study`` with their keys, and as columns."""
    import numpy as np

    units = {}
    for r in rows:
        if r["error"] is None:
            units = r["units"]
            break
    table = []
    for r in rows:
        row = {"point": r["point"]}
        row.update(zip(keys, values[r["point"]]))
        row.update({m: r["metrics"].get(m) for m in units})
        row["error"] = r["error"]
        table.append(row)
    columns = {}
    for name in ["point", *keys, *units]:
        col = [row[name] for row in table]
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) or v is None for v in col):
            columns[name] = np.array([np.nan if v is None else v for v in col], dtype=float)
        else:
            columns[name] = col
    columns["error"] = [row["error"] for row in table]
    return {"keys": keys, "metrics": list(units), "units": units, "rows": table,
            "columns": columns}


__all__ = ["Error", "InputError", "RunError", "run", "sweep", "torque_drag", "validate"]
