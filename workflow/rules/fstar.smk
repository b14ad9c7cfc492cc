# FS-TAR models of each condition's averages (thesis chapters 5-7): BIC grid, APD-refined model, model PSD.

GRID_KEYS = ("na_range", "pa_range", "ps_grid", "basis", "variance")
MODEL_KEYS = ("basis", "extended_basis", "apd_threshold", "apd_ar_deviation", "variance", "psd_time_step", "long_average")
PSD_KEYS = ("psd_frequencies", "psd_time_step", "n_harmonics")


rule fstar_order_grid:
    input:
        "results/{prefix}tsa/{condition}.nc",
    output:
        "results/{prefix}fstar/{condition}_order_grid.nc",
    params:
        cfg=params_file(fstar_params(*GRID_KEYS)),
        schema=SCHEMA["fstar_grid"],
    log:
        "logs/{prefix}fstar/{condition}_order_grid.log",
    benchmark:
        "results/benchmarks/fstar_order_grid/{prefix}fstar/{condition}_order_grid.tsv",
    threads: 1
    resources:
        mem_mb=600,
        runtime=10,
    shell:
        "gearfault -v fstar grid --inputs {input:q} --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule fstar_model:
    input:
        "results/{prefix}tsa/{condition}.nc",
        "results/{prefix}fstar/{condition}_order_grid.nc",
    output:
        "results/{prefix}fstar/{condition}_model.nc",
    params:
        cfg=params_file(fstar_params(*MODEL_KEYS)),
        schema=SCHEMA["fstar_model"],
    log:
        "logs/{prefix}fstar/{condition}_model.log",
    benchmark:
        "results/benchmarks/fstar_model/{prefix}fstar/{condition}_model.tsv",
    threads: 1
    resources:
        mem_mb=1400,
        runtime=30,
    shell:
        "gearfault -v fstar model --inputs {input:q} --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule fstar_psd:
    localrule: True
    input:
        "results/{prefix}fstar/{condition}_model.nc",
    output:
        "results/{prefix}fstar/{condition}_psd.nc",
    params:
        cfg=params_file(fstar_params(*PSD_KEYS)),
        schema=SCHEMA["fstar_psd"],
    log:
        "logs/{prefix}fstar/{condition}_psd.log",
    benchmark:
        "results/benchmarks/fstar_psd/{prefix}fstar/{condition}_psd.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    shell:
        "gearfault -v fstar psd --inputs {input:q} --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"
