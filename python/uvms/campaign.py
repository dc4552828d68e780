"""Campaigns from Python: one campaign file (docs/campaign_format.md) run on this machine's cores,
or on a Dask distributed cluster, into the folder `uvms sweep` writes.

    import uvms.campaign
    result = uvms.campaign.run("campaigns/case2_attitude_noise.yaml", out="runs/c2")
    result.statistics["bands"]["base_attitude"]["wilson95"]

    from distributed import Client
    with Client("tcp://scheduler:8786") as client:
        uvms.campaign.run("campaigns/case2_attitude_noise.yaml", out="runs/c2", client=client)

Without a client the runs go to the C++ thread pool of `uvms sweep`. With one, they go to the
cluster's workers in chunks of runs per task; each worker runs its chunk with the C++ library and
hands back the rows, and this process appends them to the folder as chunks finish. A row is a
function of the campaign file and the run's index alone, so the folder's files are the same
byte for byte whichever route ran them, and a folder either route began can be finished by the
other. `python -m uvms.campaign CAMPAIGN --dask ADDRESS` (what `uvms sweep --dask` runs) is the
same from a shell.

Every worker needs this package and the campaign's scenario and model files at the same paths
as here (a shared file system, or the same checkout on every machine); built-in scenarios need
nothing.
"""

from __future__ import annotations

import argparse
import functools
import json
import math
import os
import signal
import sys
import time
from typing import Any, Callable, Optional

from . import _uvms
from ._uvms import Campaign, CampaignFolder, CampaignRun  # noqa: F401  (the API)

__all__ = ["Campaign", "CampaignFolder", "CampaignRun", "CampaignResult", "load", "run", "main"]


def load(path: str | os.PathLike) -> Campaign:
    """Reads and checks a campaign file (uvms.InputError naming the line and key if it is bad)."""
    return _uvms.load_campaign(os.fspath(path))


class CampaignResult:
    """What a campaign run did: total, done_before, done_now, complete, and the files runs_csv
    and campaign_json (statistics: campaign.json as a dict; dataframe(): runs.csv in pandas)."""

    def __init__(self, fields: dict[str, Any]):
        self.total: int = fields["total"]
        self.done_before: int = fields["done_before"]
        self.done_now: int = fields["done_now"]
        self.complete: bool = fields["complete"]
        self.runs_csv: str = fields["runs_csv"]
        self.campaign_json: str = fields["campaign_json"]

    @property
    def statistics(self) -> dict[str, Any]:
        """campaign.json: pass rates with their Wilson intervals, percentiles, worst runs."""
        with open(self.campaign_json) as f:
            return json.load(f)

    def dataframe(self):
        """runs.csv as a pandas DataFrame (needs pandas: pip install 'uvms[pandas]')."""
        import pandas as pd

        return pd.read_csv(self.runs_csv, keep_default_na=False, na_values=["", "nan"])

    def __repr__(self) -> str:
        return (f"CampaignResult({self.done_before + self.done_now} of {self.total} runs, "
                f"{self.done_now} now, complete={self.complete}, {self.runs_csv!r})")


def _keep_logs(keep_logs: str) -> tuple[str, int]:
    """'none', 'all' or 'worst:K' as (mode, K)."""
    if keep_logs in ("none", "all"):
        return keep_logs, 0
    if keep_logs.startswith("worst:"):
        k = keep_logs[len("worst:"):]
        if k.isdigit() and len(k) <= 6 and int(k) > 0:
            return "worst", int(k)
    raise ValueError(f"keep_logs: expected 'none', 'all' or 'worst:K' with K >= 1, got {keep_logs!r}")


@functools.lru_cache(maxsize=8)
def _campaign_on_worker(text: str, source: str, directory: str) -> Campaign:
    """A worker's copy of the campaign, parsed once per process and campaign."""
    return _uvms.parse_campaign(text, source, directory)


def _run_chunk(text: str, source: str, directory: str, indices: list[int],
               keep_log: bool) -> list[CampaignRun]:
    """A Dask task: runs `indices` of the campaign and returns their rows."""
    campaign = _campaign_on_worker(text, source, directory)
    return [_uvms.run_campaign_index(campaign, i, keep_log) for i in indices]


def _default_out(campaign: Campaign) -> str:
    return os.path.join("runs", campaign.name)


def _progress_line(done: int, total: int, passed: int, seconds: float, done_now: int) -> None:
    left = seconds / done_now * (total - done) if done_now > 0 else 0.0
    rate = 100.0 * passed / done if done else 0.0
    sys.stderr.write(f"\r  {done} / {total} runs, {rate:.1f} % passed every band, "
                     f"{left:.0f} s left   ")
    sys.stderr.flush()


def run(path: str | os.PathLike, *, out: Optional[str | os.PathLike] = None, client=None,
        jobs: int = 0, keep_logs: str = "none", chunk: Optional[int] = None,
        progress: bool | Callable[[int, int, int, float, int], None] = False) -> CampaignResult:
    """Runs the campaign file's runs that `out` (default runs/<name>) does not hold yet.

    client: a distributed.Client: the runs go to its workers, `chunk` runs per task (default:
        about eight tasks per worker, at most 100 runs each); None: this process's threads,
        `jobs` of them (0: every core).
    keep_logs: 'none', 'all' or 'worst:K' (the K worst runs, run again here at the end).
    progress: True for a progress line on standard error, or a function called with
        (done, total, passed, seconds, done_now) after each run (each chunk with a client).

    Ctrl-C stops after the runs (chunks) in flight, with every finished row kept, and raises
    KeyboardInterrupt; running the same call again goes on. Raises uvms.InputError for a bad
    campaign file or a folder holding another campaign's runs.
    """
    path = os.fspath(path)
    mode, worst = _keep_logs(keep_logs)
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 0:
        raise ValueError(f"jobs must be an int >= 0 (0: every core), got {jobs!r}")
    if chunk is not None and (isinstance(chunk, bool) or not isinstance(chunk, int) or chunk < 1):
        raise ValueError(f"chunk must be an int >= 1, got {chunk!r}")
    with open(path, encoding="utf-8") as f:
        text = f.read()
    directory = os.path.dirname(os.path.abspath(path))
    campaign = _uvms.parse_campaign(text, path, directory)
    out = os.fspath(out) if out is not None else _default_out(campaign)
    report = _progress_line if progress is True else (progress or None)
    if client is None:
        if chunk is not None:
            raise ValueError("chunk is for a Dask client's tasks; without one, give jobs")
        fields = _uvms._run_sweep(campaign, out, jobs, mode, worst, report)
        if progress is True:
            sys.stderr.write("\n")
        error = fields.pop("error")
        if error is not None:
            raise error
        return CampaignResult(fields)
    if jobs:
        raise ValueError("jobs is for this process's threads; with a client, its workers run "
                         "the runs (give chunk for the runs per task)")
    return _run_on_dask(campaign, text, path, directory, out, client, mode, worst, chunk, report)


def _run_on_dask(campaign: Campaign, text: str, path: str, directory: str, out: str, client,
                 mode: str, worst: int, chunk: Optional[int], report) -> CampaignResult:
    from distributed import as_completed

    folder = CampaignFolder(campaign, out)
    todo = folder.todo()
    fields = {"total": folder.total, "done_before": folder.done, "done_now": 0,
              "runs_csv": folder.runs_csv, "campaign_json": folder.campaign_json}
    if chunk is None:
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        chunk = min(100, max(1, math.ceil(len(todo) / (8 * workers))))
    keep_log = mode == "all"
    chunks = [todo[i:i + chunk] for i in range(0, len(todo), chunk)]
    futures = [client.submit(_run_chunk, text, path, directory, c, keep_log, pure=False)
               for c in chunks]
    start = time.monotonic()
    interrupted: Optional[BaseException] = None
    pending = as_completed(futures)
    try:
        for future in pending:
            for r in future.result():
                folder.append(r)
                fields["done_now"] += 1
            if report:
                report(folder.done, folder.total, folder.passed, time.monotonic() - start,
                       fields["done_now"])
    except KeyboardInterrupt as e:
        interrupted = e
        client.cancel(futures)
    except BaseException:
        client.cancel(futures)
        folder.finish(0)
        raise
    if report is _progress_line:
        sys.stderr.write("\n")
    fields["complete"] = folder.finish(worst if interrupted is None else 0)
    if interrupted is not None:
        raise interrupted
    return CampaignResult(fields)


def main(argv: Optional[list[str]] = None) -> int:
    """python -m uvms.campaign CAMPAIGN [--dask ADDRESS] [--jobs N] [--out DIR] [--chunk N]
    [--keep-logs none|all|worst:K] [--quiet]: uvms sweep from Python (what uvms sweep --dask
    runs). Exit 0 when every run is in runs.csv, 128 + N when signal N stopped it, 2 for a bad
    campaign file or argument, 1 for another error."""
    parser = argparse.ArgumentParser(
        prog="python -m uvms.campaign",
        description="Run a campaign (docs/campaign_format.md) on this machine or a Dask cluster")
    parser.add_argument("campaign", help="campaign file (YAML)")
    parser.add_argument("--dask", metavar="ADDRESS",
                        help="a Dask scheduler (tcp://host:8786); without it, this machine's cores")
    parser.add_argument("--jobs", type=int, default=0, help="threads without --dask (0: every core)")
    parser.add_argument("--out", help="output directory (default: runs/<campaign name>)")
    parser.add_argument("--chunk", type=int, help="runs per Dask task (default: about 8 per worker)")
    parser.add_argument("--keep-logs", default="none", help="none, all or worst:K (default none)")
    parser.add_argument("--quiet", action="store_true", help="no progress on standard error")
    args = parser.parse_args(argv)

    stopped = {"signal": 0}

    def on_signal(signum, frame):
        stopped["signal"] = signum
        raise KeyboardInterrupt

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    show = not args.quiet and sys.stderr.isatty()
    client = None
    try:
        campaign = load(args.campaign)
        out = args.out or _default_out(campaign)
        if not args.quiet:
            where = f" on {args.dask}" if args.dask else ""
            print(f"uvms sweep: {campaign.name} ({campaign.source}), {campaign.runs} runs of "
                  f"{campaign.scenario} into {out}{where}", file=sys.stderr)
        if args.dask:
            if args.jobs:
                raise ValueError("--jobs is for this machine's threads; with --dask, the "
                                 "cluster's workers run the runs (give --chunk)")
            from distributed import Client

            client = Client(args.dask, timeout="30s")
        result = run(args.campaign, out=out, client=client, jobs=args.jobs,
                     keep_logs=args.keep_logs, chunk=args.chunk, progress=show)
    except KeyboardInterrupt:
        if show:
            sys.stderr.write("\n")
        signum = stopped["signal"] or signal.SIGINT
        print(f"uvms sweep: stopped by signal {signum}; the finished rows are kept, run the same "
              "command again to go on", file=sys.stderr)
        return 128 + signum
    except (_uvms.InputError, ValueError) as e:
        print(f"uvms sweep: {e}", file=sys.stderr)
        return 2
    except Exception as e:  # noqa: BLE001  (a tool's last word: the message, exit 1)
        print(f"uvms sweep: {type(e).__name__}: {e}", file=sys.stderr)
        return 1
    finally:
        if client is not None:
            client.close()
    print(f"{campaign.name}: {result.done_before + result.done_now} of {result.total} runs in "
          f"{result.runs_csv} ({result.done_now} run now, {result.done_before} before); "
          f"statistics in {result.campaign_json}")
    return 0 if result.complete else 1


if __name__ == "__main__":
    # the module under its own name, so that the tasks sent to the workers are
    # uvms.campaign._run_chunk, which they import, and not this __main__'s
    import uvms.campaign

    sys.exit(uvms.campaign.main())
