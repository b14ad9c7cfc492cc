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


rule figure_spur_stiffness:
    input:
        "results/spur/mesh_stiffness.nc",
    output:
        "results/figures/ch3/spur_mesh_stiffness.{ext}",
    wildcard_constraints:
        ext=r"png|svg|pdf",
    params:
        cfg=figure_params(),
    log:
        "logs/figures/spur_mesh_stiffness_{ext}.log",
    shell:
        "gearfault figure-spur stiffness --inputs {input:q} --out {output:q} --params {params.cfg:q} > {log:q} 2>&1"


rule figure_spur_case:
    input:
        "results/spur/{case}.nc",
    output:
        "results/figures/ch3/spur_{case}.{ext}",
    wildcard_constraints:
        case="healthy|pitted|cracked",
        ext=r"png|svg|pdf",
    params:
        cfg=figure_params(),
    log:
        "logs/figures/spur_{case}_{ext}.log",
    shell:
        "gearfault figure-spur case --inputs {input:q} --out {output:q} --params {params.cfg:q} > {log:q} 2>&1"


rule figure_spur_comparison:
    input:
        expand("results/spur/{case}.nc", case=CFG["spur"]["cases"]),
    output:
        "results/figures/ch3/spur_comparison.{ext}",
    wildcard_constraints:
        ext=r"png|svg|pdf",
    params:
        cfg=figure_params(),
    log:
        "logs/figures/spur_comparison_{ext}.log",
    shell:
        "gearfault figure-spur comparison --inputs {input:q} --out {output:q} --params {params.cfg:q} > {log:q} 2>&1"
