# Figures drawn from artefacts.


rule figure_modes:
    input:
        "results/verification/modal_table.nc",
    output:
        "results/figures/ch3/modes_N{n}.{ext}",
    wildcard_constraints:
        n=r"\d+",
        ext=r"png|svg|pdf",
    params:
        cfg=figure_params(),
    log:
        "logs/figures/modes_N{n}_{ext}.log",
    resources:
        mem_mb=800,
        runtime=5,
    shell:
        "gearfault figure-modes --input {input:q} --n-planets {wildcards.n} --out {output:q}"
        " --params {params.cfg:q} > {log:q} 2>&1"
