"""`lgp batch`: solve many problems, one JSON line per problem and seed, appended as each ends.

The results file is the batch's only state, and it is kept exact: every record is one `write`
of a whole line followed by `fsync`, one batch at a time holds an exclusive lock on the file, a
torn last line (a batch killed mid-write) is cut away before appending and its problem re-run,
and a worker that dies becomes an "error" record instead of ending the batch. Reading the file,
the newest record of each (problem path, seed) wins, so `--retry-failed` can append a new
record for a problem whose last one was "error" or "budget" without rewriting the old one.

Modules: `discovery` (which folders are problems), `results_file` (lock, repair, append,
read), `worker` (one problem -> one record), `local` (one process per problem on this
machine), `cluster` (the same tasks on a Dask cluster), `run` (the command itself).
"""

from lgp.batch.run import run_batch

__all__ = ["run_batch"]
