"""render3d.batch: many renders at once, on local processes or on a Dask cluster.

``render_many(jobs, client=None)`` takes the jobs of ``render3d batch`` (dicts with the keys of
a job line: "scene", "output", "imgsize", "D", "t", any render option by its CLI name) and
renders them on a ``dask.distributed.Client``'s workers, or without one on a pool of local
processes. The workers need only this module; they read the scene files (give paths they can
see: a shared folder on a real cluster) and send each image back as its file's bytes, which
are written here, under ``out_dir``. Every job's result is a record as in ``render3d batch``'s
results.jsonl (also written to ``out_dir/results.jsonl``); a job whose output is already
there with the same inputs (the scene's text, the files it read, the options) is not rendered
again, so an interrupted batch resumes. See docs/batch.md.
"""

import hashlib
import json
import os
import sys
import time

__all__ = ["render_many", "read_jobs"]

# Keys with a meaning of their own; every other key is a render option.
_RESERVED = {"o", "d", "deps", "diagnostics", "aov"}
# The CLI's options that render_file() takes under the same name (dashes as underscores).
_KEYWORDS = {"imgsize", "camera", "shading", "aa", "background", "threads", "view", "viewall", "autocenter",
             "projection", "fov", "scanline", "shadows", "stereo", "eye_separation", "axes"}
# Options of the CLI that change no pixels: accepted and left out.
_IGNORED = {"quiet", "q"}


class _JobError(Exception):
    """A job that cannot be run as written (told in its record, not raised)."""


def read_jobs(path):
    """The jobs of a JSON-lines file, as dicts (blank lines skipped). A line that is no JSON
    object becomes {"error": message, "line": n}, which render_many reports as a failed job."""
    jobs = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                job = json.loads(line)
                if not isinstance(job, dict):
                    raise ValueError("a job is a JSON object")
            except ValueError as e:
                job = {"error": f"{path}:{number}: not a JSON object: {e}"}
            job.setdefault("line", number)
            jobs.append(job)
    return jobs


def _sequence(value, name, kind):
    if isinstance(value, str):
        value = value.split(",")
    if not isinstance(value, (list, tuple)):
        raise _JobError(f'"{name}": expected a list or "a,b,..." text, got {value!r}')
    try:
        return [kind(v) for v in value]
    except (TypeError, ValueError):
        raise _JobError(f'"{name}": expected numbers, got {value!r}') from None


def _keywords(job):
    """render_file()'s keywords for a job (the CLI's options, mapped), and whether --werror."""
    kw, werror = {}, False
    for key, value in job.items():
        if key in ("scene", "output", "line", "error"):
            continue
        name = key.replace("-", "_")
        if key in _RESERVED:
            raise _JobError(f'"{key}" cannot be set in a batch')
        if key == "D":
            if isinstance(value, dict):
                kw["defines"] = value
            elif isinstance(value, list) and all(isinstance(v, str) for v in value):
                kw["defines"] = value
            else:
                raise _JobError('"D": expected {"name": value, ...} or ["name=expression", ...]')
        elif key == "t":
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise _JobError('"t": expected a number ($t)')
            kw["t"] = float(value)
        elif key == "werror":
            werror = bool(value)
        elif key in _IGNORED or value is None:
            continue
        elif name == "no_shadows":
            if value:
                kw["shadows"] = False
        elif name == "imgsize":
            kw["imgsize"] = tuple(_sequence(value, key, int))
        elif name == "camera":
            kw["camera"] = _sequence(value, key, float)
        elif name == "background" and isinstance(value, list):
            kw["background"] = tuple(value)
        elif name in _KEYWORDS:
            kw[name] = value
        else:
            raise _JobError(f'"{key}" is not available in render3d.batch (render3d batch on the command line has it)'
                            if name in ("color", "light", "timeout") else f'"{key}": unknown render option')
    return kw, werror


def _diagnostic(severity, message, file=None, line=0, column=0, notes=()):
    return {"file": file, "line": line, "column": column, "severity": severity, "message": message,
            "notes": [{"file": None, "line": 0, "column": 0, "message": n} for n in notes]}


def _from_error(e):
    import render3d
    if isinstance(e, render3d.Error):
        return _diagnostic("error", e.message, e.file, e.line, e.column, e.notes)
    return _diagnostic("error", f"{type(e).__name__}: {e}")


def _default_threads(pool):
    """Threads for one render: the machine's cores shared out among the renders it runs at
    once (pool: a number, or {host: number} for a cluster's machines)."""
    if isinstance(pool, dict):
        try:
            from distributed import get_worker
            host = get_worker().address.rsplit(":", 1)[0]
            pool = pool.get(host)
        except (ImportError, ValueError):
            pool = None
    return max(1, (os.cpu_count() or 1) // max(1, pool or 1))


def _renders_by_host(client):
    """{worker host: renders it runs at once}: the threads of all its worker processes."""
    out = {}
    for address, worker in client.scheduler_info().get("workers", {}).items():
        host = address.rsplit(":", 1)[0]
        out[host] = out.get(host, 0) + int(worker.get("nthreads", 1))
    return out


def _run_task(task):
    """One job on a worker: render_file, the image as its file's bytes. Never raises."""
    import tempfile
    import warnings

    import render3d

    start = time.perf_counter()
    result = {"ok": False, "diagnostics": [], "echo": [], "files": [], "image": None}
    kw = dict(task["keywords"])
    kw.setdefault("threads", _default_threads(task.get("pool")))
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", render3d.SceneWarning)
            image = render3d.render_file(task["scene"], echo=result["echo"].append, files=result["files"], **kw)
        for w in caught:
            m = w.message
            if isinstance(m, render3d.SceneWarning):
                result["diagnostics"].append(_diagnostic(m.severity, m.message, m.file, m.line, m.column, m.notes))
        if task["werror"] and any(d["severity"] == "warning" for d in result["diagnostics"]):
            raise render3d.Error("warnings treated as errors (werror)")
        suffix = os.path.splitext(task["output"])[1] or ".png"
        with tempfile.TemporaryDirectory(prefix="render3d-batch-") as folder:
            path = os.path.join(folder, "image" + suffix)
            render3d.write_image(image, path)
            with open(path, "rb") as f:
                result["image"] = f.read()
        result["ok"] = True
    except Exception as e:  # every failure is the job's, told in its record
        result["diagnostics"].append(_from_error(e))
    result["seconds"] = round(time.perf_counter() - start, 3)
    return result


def _file_sha256(path):
    try:
        with open(path, "rb") as f:
            return hashlib.sha256(f.read()).hexdigest()
    except OSError:
        return None


def _request(job):
    # As render3d batch writes it (nlohmann::json's dump: sorted keys, no spaces).
    return json.dumps({k: v for k, v in job.items() if k != "line"}, sort_keys=True, separators=(",", ":"),
                      ensure_ascii=False)


def _inputs_hash(job, files):
    import render3d
    text = f"render3d {render3d.__version__}\n{_request(job)}\n"
    for f in files:
        text += f"{f}\n{_file_sha256(f) or 'missing'}\n"
    return hashlib.sha256(text.encode("utf-8", "surrogateescape")).hexdigest()


def _previous(path):
    out = {}
    try:
        with open(path, encoding="utf-8") as f:
            for line in f:
                try:
                    r = json.loads(line)
                except ValueError:
                    continue  # cut by an interrupted run: that job renders again
                if isinstance(r, dict) and isinstance(r.get("output"), str):
                    out[r["output"]] = r
    except OSError:
        pass
    return out


def _up_to_date(job, output_path, previous):
    if not previous or not previous.get("ok") or not isinstance(previous.get("files"), list):
        return False
    if _file_sha256(output_path) != previous.get("sha256"):
        return False
    return previous.get("inputs") == _inputs_hash(job, previous["files"])


def _write_atomically(path, data):
    folder = os.path.dirname(path) or "."
    os.makedirs(folder, exist_ok=True)
    temp = os.path.join(folder, f".{os.path.basename(path)}.{os.getpid()}.tmp")
    with open(temp, "wb") as f:
        f.write(data)
    os.replace(temp, path)


class _Progress:
    """tqdm when it is installed, else a one-line bar; only on a terminal."""

    def __init__(self, total, enabled):
        self.total, self.done, self.start = total, 0, time.monotonic()
        self.enabled = enabled if enabled is not None else sys.stderr.isatty()
        self.bar = None
        if self.enabled:
            try:
                from tqdm import tqdm
                self.bar = tqdm(total=total, unit="job", desc="batch")
            except ImportError:
                pass

    def step(self):
        self.done += 1
        if not self.enabled:
            return
        if self.bar is not None:
            self.bar.update(1)
            return
        filled = 30 * self.done // max(1, self.total)
        sys.stderr.write(f"\rbatch [{'#' * filled}{' ' * (30 - filled)}] {self.done}/{self.total} jobs, "
                         f"{time.monotonic() - self.start:.1f} s")
        sys.stderr.flush()

    def close(self):
        if self.bar is not None:
            self.bar.close()
        elif self.enabled and self.total:
            sys.stderr.write("\n")


def _completed_local(tasks, workers):
    """(index, result) as each task ends, on a pool of local processes (spawned: a fork of a
    process whose library threads are running could deadlock)."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool

    workers = max(1, min(workers or os.cpu_count() or 1, len(tasks)))
    for task in tasks:
        task["pool"] = workers
    with ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = {pool.submit(_run_task, task): task["index"] for task in tasks}
        for future in as_completed(futures):
            try:
                yield futures[future], future.result()
            except BrokenProcessPool:
                yield futures[future], {"ok": False, "seconds": 0.0, "echo": [], "files": [], "image": None,
                                        "diagnostics": [_diagnostic("error", "the worker process ended abruptly "
                                                                    "(a crash or a kill); run the batch again")]}


def _completed_dask(tasks, client):
    """(index, result) as each task ends, on the client's cluster. A worker that dies takes
    its tasks with it and the scheduler runs them again elsewhere (distributed's
    allowed-failures); only a task that keeps killing workers fails."""
    from distributed import as_completed

    pool = _renders_by_host(client)
    for task in tasks:
        task["pool"] = pool
    futures = client.map(_run_task, tasks, pure=False)
    index = {f.key: t["index"] for f, t in zip(futures, tasks)}
    for future in as_completed(futures):
        try:
            result = future.result()
        except Exception as e:  # KilledWorker, a lost connection
            result = {"ok": False, "seconds": 0.0, "echo": [], "files": [], "image": None,
                      "diagnostics": [_diagnostic("error", f"{type(e).__name__}: {e}")]}
        yield index[future.key], result
        future.release()


def render_many(jobs, client=None, *, out_dir=None, base_dir=None, workers=None, force=False, progress=None):
    """Renders the jobs; returns their records in order (as render3d batch's results.jsonl).

    jobs: dicts as the lines of a render3d batch job file, or the path of such a file
    (.jsonl; then its folder is base_dir). client: a dask.distributed.Client, or None for
    local processes (workers of them, default one per core). out_dir: where outputs and
    results.jsonl go (default: the current folder). base_dir: the folder scene paths are
    relative to (default: the current folder). force: render even what is up to date.
    progress: None shows a bar when stderr is a terminal (tqdm when installed).
    A failing job is reported in its record ("ok": false, "diagnostics"), never raised.
    """
    if isinstance(jobs, (str, os.PathLike)):
        if base_dir is None:
            base_dir = os.path.dirname(os.fspath(jobs))
        jobs = read_jobs(jobs)
    jobs = [dict(j) for j in jobs]
    out_dir = os.fspath(out_dir) if out_dir is not None else "."
    base_dir = os.fspath(base_dir) if base_dir is not None else "."
    os.makedirs(out_dir, exist_ok=True)
    results_path = os.path.join(out_dir, "results.jsonl")
    previous = {} if force else _previous(results_path)

    records, tasks, outputs = [None] * len(jobs), [], {}
    for i, job in enumerate(jobs):
        scene, output = job.get("scene"), job.get("output")
        record = {"output": output, "scene": scene, "line": job.get("line", i + 1)}
        try:
            if "error" in job:
                raise _JobError(job["error"])
            if not isinstance(scene, str) or not scene:
                raise _JobError('the job has no "scene" (the scene or mesh file)')
            if output is None:
                output = record["output"] = os.path.splitext(os.path.basename(scene))[0] + ".png"
            if not isinstance(output, str) or not output:
                raise _JobError('"output": expected a file name')
            if os.path.isabs(output) or os.path.normpath(output).split(os.sep)[0] == "..":
                raise _JobError(f'"output": \'{output}\' is outside the output folder (give a path relative to it)')
            if output in outputs:
                raise _JobError(f"jobs {outputs[output] + 1} and {i + 1} both write '{output}'")
            outputs[output] = i
            keywords, werror = _keywords(job)
        except _JobError as e:
            records[i] = {**record, "ok": False, "sha256": None, "seconds": 0.0,
                          "diagnostics": [_diagnostic("error", str(e))]}
            continue
        record["scene"] = os.path.normpath(os.path.join(base_dir, scene))
        output_path = os.path.join(out_dir, output)
        if _up_to_date(job, output_path, previous.get(output)):
            records[i] = {**previous[output], "skipped": True}
            continue
        tasks.append({"index": i, "scene": os.path.abspath(record["scene"]), "output": output,
                      "keywords": keywords, "werror": werror, "record": record})

    bar = _Progress(len(tasks), progress)
    by_index = {t["index"]: t for t in tasks}
    # The tasks as sent: without what only this side needs.
    sent = [{k: v for k, v in t.items() if k != "record"} for t in tasks]
    completed = _completed_dask(sent, client) if client is not None else _completed_local(sent, workers)
    with open(results_path, "a", encoding="utf-8") as log:
        for index, result in completed:
            task = by_index[index]
            record = dict(task["record"])
            output_path = os.path.join(out_dir, task["output"])
            ok = bool(result["ok"])
            if ok:
                _write_atomically(output_path, result["image"])
            record["ok"] = ok
            record["sha256"] = hashlib.sha256(result["image"]).hexdigest() if ok else None
            record["seconds"] = result["seconds"]
            record["diagnostics"] = result["diagnostics"]
            if result["echo"]:
                record["echo"] = result["echo"]
            if ok:
                files = [os.path.abspath(f) for f in result["files"]]
                record["files"] = files
                record["inputs"] = _inputs_hash(jobs[index], files)
            records[index] = record
            # Appended as each job ends, so that an interrupted batch keeps what it did.
            log.write(json.dumps(record, ensure_ascii=False) + "\n")
            log.flush()
            bar.step()
    bar.close()
    _write_atomically(results_path,
                      "".join(json.dumps(r, ensure_ascii=False) + "\n" for r in records).encode("utf-8"))
    return records
