"""Grade a folder of submitted notebooks: ``python -m wecode grade SUBMISSIONS... -o grades.csv``.

Each notebook runs in a process of its own (``_grade_runner.py``), in a fresh folder that
holds a copy of that notebook only, under a time limit per cell and per notebook.  Run as
root, that process is the user ``nobody`` (``setpriv``) in namespaces of its own (``unshare``:
no network, a ``/proc`` showing only its own processes, and a mount namespace in which the
folders of the submissions, of the grade sheet and any ``hide`` folder are empty).  Without
root the notebook runs as the grader's user, with the time limits only, and the grader says
so.

The notebook's answers (the variables ``answer_<label>`` that the problem sets and the
classroom notebooks use) come back as plain data, and the checks grade them here, in the
grader's process: no answer, key or secret enters the student's process.  A problem set
written with a lecturer's secret (``WECODE_SECRET``) is graded with the numbers drawn from its
seed and that secret, not with numbers the notebook carries.  A build-it-yourself notebook
(``exercises.check_implementation("name", function)``) is graded by ``check_implementation``
here, on random cases of the grader's seed (:data:`GRADER_CASES_SEED`): each call of the
student's function is sent to the student's process, which runs it and sends back its value.

Sandbox, as root: the interpreter of a virtual environment may live in root's home (a pyenv
Python, as on the course's machines: ``/root`` is closed to others), where ``nobody`` cannot run
it; the mount namespace then mounts an empty folder over ``/root`` with only the interpreter's
folder (``/root/.pyenv``) mounted back, and the same for any closed folder on the way to the
interpreter, the virtual environment or wecode (a clean clone in root's home, for CI).  If
``unshare`` fails, ``setpriv`` alone is tried (user nobody, no namespaces); if nobody cannot
run the interpreter either, the grader stops: a student's code never runs as root.

Why not nbgrader or otter-grader: both run their hidden tests inside the student's kernel
(the tests, and so the key, enter the student's process, where the notebook can read or
replace them), and both want a course layout of their own (nbgrader: a gradebook database and
a release/collect cycle; otter: tests files written for it, and Docker for isolation).
wecode's checks are already the tests, and its seeded problem sets have one key per student:
what was missing is a runner and a sheet.  The runner is IPython's own shell (the cells run as
in Jupyter, magics included; plain Python where IPython is not installed), one process per
notebook, with no kernel or ZeroMQ sockets to start, so that a private network namespace costs
nothing and a notebook costs about a second.
"""
from __future__ import annotations

import ast
import concurrent.futures
import csv
import dataclasses
import json
import os
import pathlib
import re
import shutil
import stat
import subprocess
import sys
import tempfile
import time

RUNNER = pathlib.Path(__file__).with_name("_grade_runner.py")
#: Memory (address space) and file-size limits of a student's process.
MEMORY_BYTES = 4 * 2**30
FILE_BYTES = 64 * 2**20
COLUMNS = ["student", "notebook", "seed", "exercise", "part", "points", "out_of", "result",
           "hint", "run"]


@dataclasses.dataclass
class Submission:
    student: str
    path: pathlib.Path


@dataclasses.dataclass
class Task:
    """What to grade in one notebook: the labels, their answer variables, parts and seeds."""
    labels: list
    variables: dict                      #: label -> variable name
    parts: dict                          #: label -> part names (None: all)
    seed: int | None = None              #: the problem set's seed (shown to the student)
    drawn_seed: int | None = None        #: the seed the numbers are drawn from
    note: str = ""
    implementations: dict = dataclasses.field(default_factory=dict)  #: name -> function name


# ------------------------------------------------------------------ submissions
def find_submissions(paths) -> list[Submission]:
    """The notebooks to grade: files as given, folders searched (``*.ipynb``, recursively).

    The student is the file's name without ``.ipynb``, or, for a notebook in a sub-folder of a
    folder given (one folder per student, as an LMS downloads them), that sub-folder's name.
    """
    found = []
    for given in map(pathlib.Path, paths):
        if given.is_file():
            found.append(Submission(given.stem, given))
        elif given.is_dir():
            for nb in sorted(given.rglob("*.ipynb")):
                if ".ipynb_checkpoints" in nb.parts:
                    continue
                rel = nb.relative_to(given)
                found.append(Submission(rel.parts[0] if len(rel.parts) > 1 else nb.stem, nb))
        else:
            raise ValueError(f"submissions must be notebooks or folders of them; "
                             f"{str(given)!r} does not exist")
    if not found:
        raise ValueError("submissions: no notebook (.ipynb) found in "
                         + ", ".join(map(str, paths)))
    names = [s.student for s in found]
    for s in found:                       # two notebooks of one student: tell them apart
        if names.count(s.student) > 1:
            s.student = f"{s.student}/{s.path.name}"
    return found


def _check_calls(nb: dict, function: str = "check") -> list[tuple[str, str, tuple | None]]:
    """(label, variable, parts) of each ``exercises.check("label", variable, ...)`` cell (or
    of each call of ``function``, e.g. ``check_implementation("name", fn)``)."""
    calls = []
    for cell in nb.get("cells", []):
        if cell.get("cell_type") != "code":
            continue
        source = cell.get("source", "")
        source = "".join(source) if isinstance(source, list) else str(source)
        try:
            tree = ast.parse(source)
        except SyntaxError:
            continue
        for node in ast.walk(tree):
            if not (isinstance(node, ast.Call) and node.args and len(node.args) >= 2):
                continue
            name = node.func.attr if isinstance(node.func, ast.Attribute) else \
                getattr(node.func, "id", "")
            label, var = node.args[0], node.args[1]
            if name != function or not (isinstance(label, ast.Constant)
                                       and isinstance(label.value, str)
                                       and isinstance(var, ast.Name)):
                continue
            parts = None
            for kw in node.keywords:
                if kw.arg == "parts":
                    try:
                        parts = tuple(ast.literal_eval(kw.value))
                    except ValueError:
                        parts = None
            calls.append((label.value, var.id, parts))
    return calls


def task_for(nb: dict, section: str | None = None, secret: str | None = None) -> Task:
    """What to grade in ``nb``: a problem set's exercises (from its metadata, the numbers
    drawn from its seed and ``secret``), those of ``section``, or the check cells found."""
    from ._api import exercise, labels
    from .problem_sets import SECRET_ENV, salted_seed, template_labels, variable

    meta = nb.get("metadata", {}).get("wecode", {}).get("problem_set")
    calls = {label: (var, parts) for label, var, parts in _check_calls(nb)}
    if section is None and isinstance(meta, dict):
        section = str(meta.get("section"))
        seed = meta.get("seed")
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise ValueError(f"the problem set's seed is not a whole number: {seed!r}")
        if meta.get("salted") and not secret:
            raise ValueError(f"this problem set was written with a lecturer's secret: set "
                             f"{SECRET_ENV} to grade it")
        names = labels(section, designs=True) and template_labels(section,
                                                                  meta.get("template"))
        if not names:
            raise ValueError(f"the problem set's section {section!r} has no exercises")
        return Task(names, {lb: variable(lb) for lb in names}, {lb: None for lb in names},
                    seed, salted_seed(seed, secret if meta.get("salted") else None))
    if section is not None:
        names = labels(section, designs=True, extras=True)
        if not names:
            raise ValueError(f"section must be one with exercises (e.g. 3.12), got {section!r}")
        return Task(names, {lb: calls.get(lb, (variable(lb), None))[0] for lb in names},
                    {lb: calls.get(lb, (None, None))[1] for lb in names})
    known = [lb for lb in calls if _known(lb, exercise)]
    from .build import implementations
    built = {name: var for name, var, _ in _check_calls(nb, "check_implementation")
             if name in implementations()}
    if not known and not built:
        raise ValueError("no exercise to grade: the notebook is no problem set and has no "
                         "exercises.check(\"label\", answer_...) or "
                         "exercises.check_implementation(\"name\", function) cell "
                         "(give --section)")
    return Task(known, {lb: calls[lb][0] for lb in known}, {lb: calls[lb][1] for lb in known},
                note="exercises from its check cells", implementations=built)


def _known(label, exercise) -> bool:
    try:
        exercise(label)
    except KeyError:
        return False
    return True


# ------------------------------------------------------------------ the sandbox
def _reachable_by_others(path: pathlib.Path) -> pathlib.Path | None:
    """The first folder on ``path``'s way from / that others cannot enter (None: all can)."""
    for folder in [*reversed(path.parents), path]:
        try:
            mode = folder.stat().st_mode
        except OSError:
            return folder
        if stat.S_ISDIR(mode) and not mode & stat.S_IXOTH:
            return folder
    return None


def _needed_folders() -> list[pathlib.Path]:
    """What the student's process must read: the interpreter, its libraries, wecode."""
    import wecode
    folders = {pathlib.Path(sys.base_prefix), pathlib.Path(sys.prefix),
               pathlib.Path(os.path.realpath(sys.executable)).parent,
               pathlib.Path(wecode.__file__).resolve().parents[1]}
    prefixes = (sys.prefix, sys.base_prefix)       # (not root's user site-packages)
    folders |= {pathlib.Path(p) for p in sys.path if p and pathlib.Path(p).is_dir()
                and "site-packages" in p and p.startswith(prefixes)}
    return sorted(folders)


class Sandbox:
    """How a student's process is started: ``mode`` is "nobody" (root: setpriv and unshare),
    "setpriv" (root: user nobody without namespaces, where unshare fails), "none" (not root:
    the grader's user, time limits only) or "refused" (root, and nobody cannot run the
    interpreter: the grader stops); ``note`` says which and why."""

    def __init__(self, hide=(), batch: pathlib.Path | None = None):
        self.hide = [pathlib.Path(h).resolve() for h in hide]
        self.batch = batch
        # Where the namespace keeps the folders it mounts back (root's, emptied at the end).
        self.keep = pathlib.Path(tempfile.mkdtemp(prefix="wecode-grade-keep-"))
        self.mode, self.note, self.unhidden = "none", "", []
        self.env = {"PATH": "/usr/local/bin:/usr/bin:/bin", "LANG": "C.UTF-8",
                    "MPLBACKEND": "Agg", "PYDEVD_DISABLE_FILE_VALIDATION": "1",
                    "PYTHONDONTWRITEBYTECODE": "1", "PYTHONNOUSERSITE": "1",
                    "PYTHONPATH": str(pathlib.Path(__import__("wecode").__file__)
                                      .resolve().parents[1])}
        if os.name != "posix" or not hasattr(os, "geteuid") or os.geteuid() != 0:
            self.note = ("not run as root: each notebook runs as this user (it can read what "
                         "you can read); only the time limits hold")
            return
        # Root: never run a student's code as root.  First choice: nobody in namespaces of
        # its own; second: nobody alone (setpriv), where nobody can reach the interpreter;
        # otherwise stop and say why.
        failed = []
        for mode, needs in (("nobody", ("setpriv", "unshare")), ("setpriv", ("setpriv",))):
            missing = [n for n in needs if not shutil.which(n)]
            if missing:
                failed.append(f"{mode}: {', '.join(missing)} not installed")
                continue
            self.mode = mode
            probe = self._run_probe()
            if not probe:
                break
            failed.append(f"{mode}: {probe}")
        else:
            self.mode = "refused"
            self.note = ("run as root, and the notebooks cannot be run as the unprivileged user "
                         "nobody (" + "; ".join(failed) + "); run the grader as an ordinary "
                         "user instead (then only the time limits hold)")
            return
        if self.mode == "nobody":
            self.note = ("user nobody, no network, its own /proc, a copy of its notebook only; "
                         "the other submissions and the grade sheet's folder are hidden")
            needed = _needed_folders()
            self.unhidden = [h for h in self.hide
                             if any(h == n or h in n.parents for n in needed)]
        else:
            self.note = ("user nobody (setpriv) without namespaces (" + "; ".join(failed)
                         + "): files that others may read are readable by the notebooks")

    # the shell script run as root inside the new mount namespace, before setpriv
    def _script(self, work: pathlib.Path | None) -> str:
        lines = ["set -e"]
        keep = _q(self.keep)
        lines.append(f"mount -t tmpfs -o mode=0700 tmpfs {keep}")
        blocked: dict[pathlib.Path, set] = {}
        needed = _needed_folders() + ([work] if work else [])
        for folder in needed:
            b = _reachable_by_others(folder)
            if b is not None and b != folder:       # (a closed folder itself: the probe fails)
                blocked.setdefault(b, set()).add(folder.relative_to(b).parts[0])
        if self.batch is not None and work is not None:
            blocked.setdefault(self.batch, set()).add(work.relative_to(self.batch).parts[0])
        for n, (folder, children) in enumerate(sorted(blocked.items())):
            lines.append(f"mkdir -p {keep}/{n} && mount --rbind {_q(folder)} {keep}/{n}")
            lines.append(f"mount -t tmpfs -o mode=0755 tmpfs {_q(folder)}")
            for child in sorted(children):
                lines.append(f"mkdir -p {_q(folder / child)} && "
                             f"mount --rbind {keep}/{n}/{_q(child)} {_q(folder / child)}")
        for folder in self.hide:
            if any(folder == p or folder in p.parents for p in needed) or \
                    any(p in folder.parents for p in blocked):
                continue
            lines.append(f"if [ -d {_q(folder)} ]; then mount -t tmpfs -o mode=0755 tmpfs "
                         f"{_q(folder)}; fi")
        lines.append(f"umount -l {keep}")
        return "\n".join(lines)

    def close(self) -> None:
        shutil.rmtree(self.keep, ignore_errors=True)

    def command(self, work: pathlib.Path | None, argv: list[str]) -> list[str]:
        env = dict(self.env, HOME=str(work) if work else "/tmp",
                   MPLCONFIGDIR=str(work / ".matplotlib") if work else "/tmp")
        env_args = ["env", "-i", *(f"{k}={v}" for k, v in env.items())]
        if self.mode == "none":
            return env_args + argv
        if self.mode == "setpriv":
            return ["setpriv", "--reuid=nobody", "--regid=nogroup", "--clear-groups",
                    "--no-new-privs", "--inh-caps=-all", "--", *env_args, *argv]
        inner = self._script(work) + "\nexec setpriv --reuid=nobody --regid=nogroup " \
            "--clear-groups --no-new-privs --inh-caps=-all -- " + \
            " ".join(_q(a) for a in env_args + argv)
        return ["unshare", "--pid", "--fork", "--kill-child=SIGKILL", "--mount-proc", "--net",
                "--mount", "--propagation", "private", "--", "sh", "-c", inner]

    def _run_probe(self) -> str:
        cmd = self.command(None, [sys.executable, "-c", "import wecode"])
        try:
            done = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
        except (OSError, subprocess.TimeoutExpired) as exc:
            return str(exc)
        return "" if done.returncode == 0 else (done.stderr.strip().splitlines() or ["?"])[-1]


def _q(text) -> str:
    import shlex
    return shlex.quote(str(text))


@dataclasses.dataclass
class Run:
    answers: dict
    status: str                          #: "ok", or what went wrong, for the sheet
    built: dict = dataclasses.field(default_factory=dict)   #: implementation -> Result


#: The seed of the random cases on which a submitted implementation is checked (not the
#: notebooks' default 0, so that outputs learnt by heart for those cases do not pass).
GRADER_CASES_SEED = 20260


class _Channel:
    """Lines of JSON to and from the student's process, each read within a deadline."""

    def __init__(self, proc: subprocess.Popen, deadline: float):
        self.proc, self.deadline, self.buffer = proc, deadline, b""

    def send(self, obj) -> None:
        self.proc.stdin.write((json.dumps(obj) + "\n").encode())
        self.proc.stdin.flush()

    def receive(self):
        import select
        fd = self.proc.stdout.fileno()
        while b"\n" not in self.buffer:
            left = self.deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError
            ready, _, _ = select.select([fd], [], [], left)
            if ready:
                chunk = os.read(fd, 1 << 16)
                if not chunk:
                    raise EOFError
                self.buffer += chunk
        line, self.buffer = self.buffer.split(b"\n", 1)
        return json.loads(line.decode("utf-8", "replace"))


def _encode(value):
    """A case's inputs as JSON (arrays and tuples marked, for the student's process)."""
    import numpy as np
    if isinstance(value, np.ndarray):
        return {"__ndarray__": value.tolist(), "dtype": str(value.dtype)}
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, tuple):
        return {"__tuple__": [_encode(v) for v in value]}
    if isinstance(value, list):
        return [_encode(v) for v in value]
    if isinstance(value, dict):
        return {str(k): _encode(v) for k, v in value.items()}
    return value


def _student_error(kind: str, text: str) -> Exception:
    """The exception the student's function raised in its process, by its name."""
    name = kind if kind.isidentifier() else "Exception"
    return type(name, (Exception,), {"__module__": "submission"})(text)


def _remote(channel: _Channel, var: str):
    """A stand-in for the student's function ``var``: each call runs in the student's process."""
    def call(*args, **kwargs):
        channel.send({"call": var, "args": _encode(list(args)), "kwargs": _encode(kwargs)})
        reply = channel.receive()
        if "raised" in reply:
            kind, text = (list(reply["raised"]) + ["", ""])[:2]
            if kind == "NotImplementedError":
                raise NotImplementedError(text)
            raise _student_error(kind, text)
        return reply["result"]
    call.__name__ = var
    call.__module__ = "__main__"     # the student's (check_implementation refuses wecode's own)
    return call


def _check_built(task: Task, channel: _Channel) -> dict:
    """check_implementation, here, on the student's functions run in the student's process."""
    from ._core import Result
    from .build import check_implementation

    out = {}
    for name, var in task.implementations.items():
        try:
            out[name] = check_implementation(name, _remote(channel, var),
                                             seed=GRADER_CASES_SEED)
        except (TimeoutError, EOFError, ValueError):
            out[name] = Result(name, False, f"{name}: the notebook stopped answering")
            break
    return out


def _copy_font_cache(target: pathlib.Path) -> None:
    """matplotlib's font list of the grader's, so that no notebook builds its own (seconds)."""
    try:
        import matplotlib
        found = sorted(pathlib.Path(matplotlib.get_cachedir()).glob("fontlist-*.json"))
    except Exception:                               # noqa: BLE001 - only a speed-up
        return
    if found:
        target.mkdir(exist_ok=True)
        shutil.copy2(found[-1], target / found[-1].name)


def run_notebook(sub: Submission, names: list[str], sandbox: Sandbox, batch: pathlib.Path,
                 timeout: float, cell_timeout: float, task: Task | None = None) -> Run:
    """Run one submission in its own process and folder; return its answers and status (and
    the checks of its functions, for the build-it-yourself track, made here)."""
    work = pathlib.Path(tempfile.mkdtemp(prefix="s-", dir=batch))
    serve = bool(task is not None and task.implementations)
    try:
        shutil.copyfile(sub.path, work / "submission.ipynb")
        _copy_font_cache(work / ".matplotlib")
        if sandbox.mode in ("nobody", "setpriv"):
            for p in (work, *work.rglob("*")):
                os.chown(p, 65534, 65534)
        os.chmod(work, 0o700)
        orders = {"notebook": "submission.ipynb", "names": names, "serve": serve,
                  "cell_timeout": min(cell_timeout, timeout),
                  "memory_bytes": MEMORY_BYTES, "file_bytes": FILE_BYTES}
        cmd = sandbox.command(work, [sys.executable, str(RUNNER)])
        with tempfile.TemporaryFile(dir=batch) as err:
            proc = subprocess.Popen(cmd, cwd=work, stdin=subprocess.PIPE,
                                    stdout=subprocess.PIPE, stderr=err, start_new_session=True)
            channel = _Channel(proc, time.monotonic() + timeout)
            try:
                channel.send(orders)
                report = channel.receive()
                answers, errors = dict(report["answers"]), list(report["errors"])
                built = _check_built(task, channel) if serve else {}
                if serve:
                    channel.send({"done": True})
                proc.stdin.close()
                proc.wait(max(0.1, channel.deadline - time.monotonic()))
            except (TimeoutError, subprocess.TimeoutExpired):
                _kill(proc)
                return Run({}, f"stopped: the notebook ran over its time limit of {timeout:g} "
                               "s; no answers read")
            except (EOFError, BrokenPipeError, ValueError, KeyError, TypeError):
                _kill(proc)
                err.seek(0)
                tail = err.read().decode("utf-8", "replace").strip().splitlines()[-1:] or [
                    f"exit status {proc.returncode}"]
                return Run({}, f"the notebook's process ended without answers "
                               f"({tail[0][:200]})")
        status = "; ".join(f"cell {e['cell']} {e['error']}" for e in errors[:3]) or "ok"
        if len(errors) > 3:
            status += f"; and {len(errors) - 3} more cells failed"
        return Run(answers, status, built)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def _kill(proc: subprocess.Popen) -> None:
    """End the student's process and all it started (its session; its PID namespace dies
    with the namespace's first process)."""
    import signal
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    proc.kill()
    proc.wait()
    for pipe in (proc.stdin, proc.stdout):
        try:
            pipe.close()
        except OSError:
            pass


# ------------------------------------------------------------------ grading
_HINT = re.compile(r"^\s+- (?P<part>[^:]+): (?P<hint>.*)$")


def grade_answers(task: Task, answers: dict, built: dict | None = None) -> list[dict]:
    """Rows (exercise, part, points, out_of, result, hint) for the answers read, graded here
    (and for the checks of the notebook's functions, ``built``: name -> Result)."""
    from ._api import check, exercise

    rows = []
    for name in task.implementations:
        result = (built or {}).get(name)
        message = result.message if result is not None else f"{name}: not checked"
        rows.append(dict(exercise=name, part="function", points=int(bool(result)), out_of=1,
                         result="right" if result else (
                             "missing" if "not written yet" in message else "wrong"),
                         hint="" if result else " ".join(message.split(": ", 1)[-1].split())))
    for label in task.labels:
        ex = exercise(label)
        if ex.free_text:
            rows.append(dict(exercise=label, part="(written)", points=0, out_of=0,
                             result="by hand", hint="graded by hand: see "
                             f"wecode.exercises.rubric({label!r})"))
            continue
        wanted = task.parts.get(label)
        names = [p.name for p in ex.parts if wanted is None or p.name in wanted] \
            if ex.design is None else ["design"]
        value = answers.get(task.variables[label])
        if isinstance(value, dict) and set(value) == {"unreadable"}:
            result, why = None, f"the answer is not plain data ({value['unreadable'][:80]})"
        elif task.variables[label] not in answers:
            result, why = None, f"no variable {task.variables[label]} in the notebook"
        else:
            try:
                result = check(label, value, seed=task.drawn_seed, parts=wanted)
                why = ""
            except (ValueError, TypeError, KeyError, ArithmeticError) as exc:
                result, why = None, f"the answer cannot be read: {exc}"[:200]
        hints = {}
        if result is not None:
            for line in result.message.splitlines():
                m = _HINT.match(line)
                if m:
                    hints[m["part"].strip()] = m["hint"].strip()
            head = result.message.splitlines()[0]
        for name in names:
            if result is None:
                ok, hint = False, why
            else:
                ok = bool(result.parts.get(name, result.ok and ex.design is not None))
                hint = hints.get(name, "" if ok else head.split(": ", 1)[-1])
            rows.append(dict(exercise=label, part=name, points=int(ok), out_of=1,
                             result="right" if ok else ("missing" if result is None
                                                        or "no answer" in hint else "wrong"),
                             hint=hint))
    return rows


def grade(submissions, output, *, timeout: float = 120.0, cell_timeout: float = 30.0,
          jobs: int = 2, section: str | None = None, hide=(), gradebook=None,
          secret: str | None = None) -> dict:
    """Grade the notebooks ``submissions`` (files or folders) into the CSV ``output``.

    Returns a summary: per student (points, out of, run status), the sandbox used, warnings.
    """
    from .problem_sets import secret_from_env

    for name, value in (("timeout", timeout), ("cell_timeout", cell_timeout)):
        if isinstance(value, bool) or not value > 0:
            raise ValueError(f"{name} must be a positive number of seconds, got {value!r}")
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise ValueError(f"jobs must be a whole number >= 1, got {jobs!r}")
    t0 = time.perf_counter()
    secret = secret if secret is not None else secret_from_env()
    subs = find_submissions(submissions)
    output = pathlib.Path(output)
    if not output.parent.is_dir():
        raise ValueError(f"cannot write {output}: the directory {output.parent} does not exist")
    gradebook = pathlib.Path(gradebook) if gradebook else \
        output.with_name(output.stem + "-gradebook.csv")
    hidden = {s.path.resolve().parent for s in subs} | {output.resolve().parent,
                                                       gradebook.resolve().parent}
    hidden |= {pathlib.Path(h).resolve() for h in hide}
    batch = pathlib.Path(tempfile.mkdtemp(prefix="wecode-grade-"))
    os.chmod(batch, 0o711)
    cleanup = []
    try:
        sandbox = Sandbox(sorted(hidden), batch)
        cleanup.append(sandbox.close)
        if sandbox.mode == "refused":
            raise ValueError(f"no sandbox: {sandbox.note}")
        warnings = [] if sandbox.mode == "nobody" else [f"weaker sandbox: {sandbox.note}"]
        warnings += [f"{folder} holds Python or wecode, so the notebooks can see it: keep "
                     "submissions, keys and the grade sheet in folders of their own"
                     for folder in sandbox.unhidden]

        def one(sub):
            try:
                nb = json.loads(sub.path.read_text(encoding="utf-8"))
                task = task_for(nb, section, secret)
            except ValueError as exc:
                if "WECODE_SECRET" in str(exc):
                    raise
                return sub, None, Run({}, f"not graded: {exc}")
            run = run_notebook(sub, sorted(set(task.variables.values())), sandbox, batch,
                               timeout, cell_timeout, task)
            return sub, task, run

        with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
            results = list(pool.map(one, subs))
    finally:
        for close in cleanup:
            close()
        shutil.rmtree(batch, ignore_errors=True)
    rows, students = [], {}
    for sub, task, run in results:
        graded = grade_answers(task, run.answers, run.built) if task is not None else []
        seed = "" if task is None or task.seed is None else task.seed
        for r in graded:
            rows.append(dict(student=sub.student, notebook=sub.path.name, seed=seed,
                             run=run.status, **r))
        points = sum(r["points"] for r in graded)
        out_of = sum(r["out_of"] for r in graded)
        rows.append(dict(student=sub.student, notebook=sub.path.name, seed=seed,
                         exercise="TOTAL", part="", points=points, out_of=out_of,
                         result=f"{points} of {out_of}", hint="", run=run.status))
        students[sub.student] = (points, out_of, run.status)
    _write_csv(output, COLUMNS, rows)
    _write_csv(gradebook, ["student", "points", "out_of", "percent", "run"],
               [dict(student=s, points=p, out_of=o,
                     percent=f"{100.0 * p / o:.1f}" if o else "", run=r)
                for s, (p, o, r) in students.items()])
    return {"output": str(output), "gradebook": str(gradebook), "students": students,
            "sandbox": f"{sandbox.mode}: {sandbox.note}", "warnings": warnings,
            "seconds": time.perf_counter() - t0}


def _cell(value):
    """A value for a spreadsheet: text that a spreadsheet would run as a formula (a file name
    or an error message of a student's starting with =, +, - or @) is quoted with '."""
    if isinstance(value, str) and value[:1] in ("=", "+", "-", "@", "\t", "\r"):
        return "'" + value
    return value


def _write_csv(path: pathlib.Path, columns, rows) -> None:
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=columns)
        writer.writeheader()
        writer.writerows({k: _cell(v) for k, v in row.items()} for row in rows)
