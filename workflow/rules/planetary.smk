# Planetary fault simulations: rotational and 15-DOF nonlinear models, healthy / sun crack / planet crack.


rule planetary_case:
    output:
        "results/planetary/{model}_{case}.nc",
    wildcard_constraints:
        model="rotational|nonlinear",
        case="healthy|sun_crack|planet_crack",
    params:
        cfg=params_file(planetary_params()),
        schema=SCHEMA["planetary_case"],
    log:
        "logs/planetary/{model}_{case}.log",
    benchmark:
        "results/benchmarks/planetary_case/planetary/{model}_{case}.tsv",
    threads: 1
    resources:
        mem_mb=700,
        runtime=20,
    shell:
        "gearfault -v planetary case --model {wildcards.model} --case {wildcards.case} --params-file {params.cfg:q}"
        " --out {output:q} > {log:q} 2>&1"


rule planetary_sidebands:
    localrule: True
    input:
        expand(
            "results/planetary/{model}_{case}.nc",
            model=CFG["planetary"]["models"],
            case=CFG["planetary"]["cases"],
        ),
    output:
        nc="results/planetary/sidebands.nc",
        md="results/planetary/sidebands.md",
    params:
        cfg=params_file(planetary_params()),
        schema=SCHEMA["planetary_sidebands"],
    log:
        "logs/planetary/sidebands.log",
    benchmark:
        "results/benchmarks/planetary_sidebands/planetary/sidebands.tsv",
    threads: 1
    resources:
        mem_mb=700,
        runtime=10,
    shell:
        "gearfault -v planetary sidebands --params-file {params.cfg:q} --inputs {input:q} --out {output.nc:q}"
        " --markdown {output.md:q} > {log:q} 2>&1"


rule planetary_validation:
    localrule: True
    output:
        "results/planetary/validation.nc",
    params:
        cfg=params_file(planetary_params()),
        schema=SCHEMA["planetary_validation"],
    log:
        "logs/planetary/validation.log",
    benchmark:
        "results/benchmarks/planetary_validation/planetary/validation.tsv",
    threads: 1
    resources:
        mem_mb=700,
        runtime=20,
    shell:
        "gearfault -v planetary validation --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"
