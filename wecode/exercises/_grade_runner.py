"""Run one submitted notebook and report its answers (``python _grade_runner.py``).

This file is run by :mod:`wecode.exercises.grading`, as the student's process: an
unprivileged user where the grader can arrange it, in a folder holding a copy of that one
notebook.  It imports nothing of wecode (the notebook does, as a student's kernel would).
It reads its orders as JSON from standard input::

    {"notebook": "submission.ipynb", "names": ["answer_ex_3_12_1", ...],
     "cell_timeout": 30.0, "memory_bytes": ..., "file_bytes": ...}

runs the notebook's code cells one after the other in an IPython shell (magics work as in
Jupyter), each under a time limit (a cell that runs over it is stopped and the next one runs),
and writes one JSON line to the standard output it was given: the value of each name that
exists (numbers, strings, lists, dicts; anything else as ``{"unreadable": repr}``) and, per
cell, what went wrong.  What the cells print goes to ``output.txt`` in the working folder.

Then it answers calls of the notebook's functions (the build-it-yourself track), one JSON
line each way, until the line ``{"done": true}``: ``{"call": name, "args": [...], "kwargs":
{...}}`` -> ``{"result": value}`` or ``{"raised": [type name, text]}``.  The grader's
``check_implementation`` makes these calls: the inputs and the comparison stay in the
grader's process, only the student's function runs here.

Nothing the notebook does here can change its grade except its answers: the grader grades
them in its own process.
"""
import json
import os
import resource
import signal
import sys


class CellTimeout(BaseException):
    """A cell ran over its time limit."""


def _plain(value, depth=0):
    """``value`` as JSON data, or None when it is not plain data."""
    if depth > 6:
        raise TypeError("nested too deeply")
    if value is None or isinstance(value, (bool, int, float, str)):
        if isinstance(value, str) and len(value) > 10_000:
            raise TypeError("text too long")
        return value
    mod = type(value).__module__
    if mod == "numpy":
        tolist = getattr(value, "tolist", None)
        if tolist is not None:
            return _plain(tolist(), depth + 1)
    if isinstance(value, dict):
        return {str(k): _plain(v, depth + 1) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        if len(value) > 100_000:
            raise TypeError("too many values")
        return [_plain(v, depth + 1) for v in value]
    raise TypeError(type(value).__name__)


def _decode(value):
    """Arrays and tuples back from their JSON form (``{"__ndarray__": [...]}``, ...)."""
    if isinstance(value, dict):
        if "__ndarray__" in value:
            import numpy
            return numpy.asarray(value["__ndarray__"], dtype=value.get("dtype", "float64"))
        if "__tuple__" in value:
            return tuple(_decode(v) for v in value["__tuple__"])
        return {k: _decode(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_decode(v) for v in value]
    return value


def _serve(namespace, report, limit):
    """Answer the grader's calls of the notebook's functions (see the module's docstring)."""
    for line in sys.stdin:
        order = json.loads(line)
        if order.get("done"):
            return
        signal.setitimer(signal.ITIMER_REAL, limit)
        try:
            fn = namespace.get(order["call"])
            if not callable(fn):
                reply = {"raised": ["NameError", f"no function {order['call']} in the notebook"]}
            else:
                value = fn(*_decode(order.get("args", [])), **_decode(order.get("kwargs", {})))
                reply = {"result": _plain(value)}
        except CellTimeout:
            reply = {"raised": ["TimeoutError", f"the call ran over {limit:g} s"]}
        except BaseException as exc:                # noqa: BLE001 - the student's code
            reply = {"raised": [type(exc).__name__, str(exc)[:300]]}
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
        report.write(json.dumps(reply) + "\n")
        report.flush()


def _limit(kind, amount):
    if amount:
        try:
            resource.setrlimit(kind, (int(amount), int(amount)))
        except (ValueError, OSError):
            pass


def main() -> int:
    orders = json.loads(sys.stdin.readline())
    report_fd = os.dup(1)                           # the grader's pipe: only the report goes there
    stdin_fd = os.dup(0)                            # the grader's calls come this way
    out = os.open("output.txt", os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    os.dup2(out, 1)
    os.dup2(out, 2)
    devnull = os.open(os.devnull, os.O_RDONLY)
    os.dup2(devnull, 0)
    _limit(resource.RLIMIT_AS, orders.get("memory_bytes"))
    _limit(resource.RLIMIT_FSIZE, orders.get("file_bytes"))
    _limit(resource.RLIMIT_CORE, 0)
    with open(orders["notebook"], encoding="utf-8") as f:
        nb = json.load(f)
    cells = [c for c in nb.get("cells", []) if c.get("cell_type") == "code"]
    sources = ["".join(c.get("source", "")) if isinstance(c.get("source"), list)
               else str(c.get("source", "")) for c in cells]

    def on_alarm(signum, frame):
        raise CellTimeout()

    errors = []
    try:
        from IPython.core.interactiveshell import InteractiveShell

        class Shell(InteractiveShell):
            def enable_gui(self, gui=None):         # %matplotlib inline: no GUI loop here
                pass

        shell = Shell.instance()
        namespace = shell.user_ns
    except Exception:                               # noqa: BLE001 - no IPython: plain Python
        shell, namespace = None, {"__name__": "__main__"}
    limit = float(orders.get("cell_timeout", 30.0))
    for number, source in enumerate(sources, 1):
        signal.signal(signal.SIGALRM, on_alarm)
        signal.setitimer(signal.ITIMER_REAL, limit)
        try:
            if shell is not None:
                result = shell.run_cell(source, store_history=False)
                error = result.error_before_exec or result.error_in_exec
            else:                                   # magics and shell lines left out
                code = "\n".join(line for line in source.splitlines()
                                 if not line.lstrip().startswith(("%", "!")))
                error = None
                try:
                    exec(compile(code, f"<cell {number}>", "exec"), namespace)
                except BaseException as exc:        # noqa: BLE001 - the student's code
                    error = exc
        except CellTimeout as exc:
            error = exc
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
        if isinstance(error, CellTimeout):
            errors.append({"cell": number, "error": f"ran over its time limit of {limit:g} s "
                                                    "and was stopped"})
        elif error is not None:
            errors.append({"cell": number,
                           "error": f"raised {type(error).__name__}: {error}"[:300]})
    answers = {}
    for name in orders.get("names", []):
        if name in namespace:
            try:
                answers[name] = _plain(namespace[name])
            except Exception:                       # noqa: BLE001 - any object: unreadable
                try:
                    text = repr(namespace[name])[:200]
                except Exception:                   # noqa: BLE001
                    text = "?"
                answers[name] = {"unreadable": text}
    report = os.fdopen(report_fd, "w", encoding="utf-8")
    report.write(json.dumps({"answers": answers, "errors": errors}) + "\n")
    report.flush()
    if orders.get("serve"):
        sys.stdin = os.fdopen(stdin_fd, encoding="utf-8")
        signal.signal(signal.SIGALRM, on_alarm)
        _serve(namespace, report, limit)
    report.close()
    os._exit(0)                                     # no atexit hooks of the notebook's


if __name__ == "__main__":
    sys.exit(main())
