"""runs: a scenario into a results folder, as `talus run` writes it, with a callback."""
import os
import warnings

from talus import _core


class RunResult(dict):
    """what the run returns besides its folder: counts, the time step, the raw peak and final
    total force, and "stopped" (True when a callback returned False: `talus.resume(out)`
    continues from the checkpoint it left)."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None


def _finish(result, out):
    result = RunResult(result)
    result["out"] = os.fspath(out)
    if "report_error" in result:
        warnings.warn(f"talus: figures not drawn: {result['report_error']}; then run "
                      f"`talus report {out}`", RuntimeWarning, stacklevel=3)
    return result


def run(scenario, out, threads=0, force=False, on_interval=None, every=0.0,
        checkpoint_every=0.0, vtk_every=0.0, log=False, report=True):
    """runs `scenario` (a talus.Scenario) into the folder `out`: the folder `talus run` writes
    with the same keys, its report included (report=False: none).

    on_interval(view) is called every `every` simulated seconds (rounded to whole sampling
    intervals; 0: every interval) of every phase, with the state after the interval's records
    (talus.IntervalView: read-only numpy arrays over the engine's memory, valid during the call).
    returning False stops the run as a signal does: a checkpoint, and a result with
    stopped=True. ctrl-c (KeyboardInterrupt) also stops with a checkpoint, then is raised. the
    engine runs without the gil. threads=0: openmp's default (all cores)."""
    result = _core.run(scenario._spec, os.fspath(out), threads, force, checkpoint_every, vtk_every,
                       on_interval, every, log, report)
    return _finish(result, out)


def resume(out, threads=0, on_interval=None, every=0.0, checkpoint_every=0.0, vtk_every=0.0,
           log=False, report=True):
    """continues the stopped run in `out` from its checkpoint, as `talus resume`."""
    result = _core.resume(os.fspath(out), threads, checkpoint_every, vtk_every, on_interval, every,
                          log, report)
    return _finish(result, out)
