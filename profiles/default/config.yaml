# Workflow profile applied automatically by Snakemake 9 to every run of this Snakefile.
# Local runs on a 2-core machine; override with --cores / --jobs on the command line.
cores: 2
printshellcmds: false
rerun-incomplete: true
keep-going: false
# Large artefacts (> 1 MB) are checksummed too, so touching a file does not rerun its consumers.
max-checksum-file-size: 200000000
default-resources:
  mem_mb: 1000
  runtime: 10
  # A constant, not Snakemake's max(2 * input.size_mb, 1000): at `snakemake --report` time that default is left
  # an unawaited coroutine per rule, and Python prints three RuntimeWarning lines for each (about 150 in all).
  disk_mb: 1000
