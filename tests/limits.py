"""Wall-clock limits of the test suite.

They catch a hung process, never a slow one: each lies far above what the work takes on a loaded 2-core
machine (the CI DAG takes 3 minutes on a quiet host and up to 20 under heavy CPU steal). Speed is measured in
``benchmarks/`` (``make bench``), not by the tests.
"""

#: A subprocess (a CLI call, a snakemake run, a killed process's exit) that has not finished after this many
#: seconds is hung: the test fails with its output instead of blocking CI.
HUNG_S = 3600
