# Small CI configuration: merged over config/config.yaml by
#   snakemake --configfile .test/config/config.yaml
# It keeps every stage but shrinks the work so the DAG runs in seconds.
modal_table:
  n_planets: [3, 4]
figures:
  dpi: 60
