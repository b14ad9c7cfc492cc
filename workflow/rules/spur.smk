# Spur pair (Parey et al. 2006): mesh stiffness, healthy/pitted/cracked simulations, convergence, comparison.


rule spur_stiffness:
    localrule: True
    output:
        "results/spur/mesh_stiffness.nc",
    params:
        cfg=params_file(stage_params("spur", gearsets=False)),
        schema=SCHEMA["spur_stiffness"],
    log:
        "logs/spur/mesh_stiffness.log",
    benchmark:
        "results/benchmarks/spur_stiffness/spur/mesh_stiffness.tsv",
    threads: 1
    resources:
        mem_mb=700,
        runtime=5,
    shell:
        "gearfault -v spur stiffness --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule spur_case:
    output:
        "results/spur/{case}.nc",
    wildcard_constraints:
        case="healthy|pitted|cracked",
    params:
        cfg=params_file(stage_params("spur", gearsets=False)),
        schema=SCHEMA["spur_case"],
    log:
        "logs/spur/{case}.log",
    benchmark:
        "results/benchmarks/spur_case/spur/{case}.tsv",
    threads: 1
    resources:
        mem_mb=700,
        runtime=10,
    shell:
        "gearfault -v spur case --case {wildcards.case} --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule spur_convergence:
    output:
        "results/spur/convergence.nc",
    params:
        cfg=params_file(stage_params("spur", gearsets=False)),
        schema=SCHEMA["spur_convergence"],
    log:
        "logs/spur/convergence.log",
    benchmark:
        "results/benchmarks/spur_convergence/spur/convergence.tsv",
    threads: 1
    resources:
        mem_mb=700,
        runtime=10,
    shell:
        "gearfault -v spur convergence --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule spur_comparison:
    localrule: True
    input:
        expand("results/spur/{case}.nc", case=CFG["spur"]["cases"]),
    output:
        nc="results/spur/comparison.nc",
        md="results/spur/comparison.md",
    params:
        cfg=params_file(stage_params("spur", gearsets=False)),
        schema=SCHEMA["spur_comparison"],
    log:
        "logs/spur/comparison.log",
    benchmark:
        "results/benchmarks/spur_comparison/spur/comparison.tsv",
    threads: 1
    resources:
        mem_mb=700,
        runtime=10,
    shell:
        "gearfault -v spur comparison --params-file {params.cfg:q} --inputs {input:q} --out {output.nc:q}"
        " --markdown {output.md:q} > {log:q} 2>&1"
