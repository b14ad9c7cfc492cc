# Model verification against the literature: kinematics, the Lin & Parker (1999)
# modal table and the Parker & Lin (2004) mesh phasing.


rule kinematics:
    localrule: True
    output:
        "results/verification/kinematics.nc",
    params:
        cfg=params_file(stage_params("kinematics")),
        schema=SCHEMA["kinematics"],
    log:
        "logs/verification/kinematics.log",
    benchmark:
        "results/benchmarks/kinematics/verification/kinematics.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "gearfault -v kinematics --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule modal_table:
    localrule: True
    output:
        "results/verification/modal_table.nc",
    params:
        cfg=params_file(stage_params("modal_table", gearsets=False)),
        schema=SCHEMA["modal_table"],
    log:
        "logs/verification/modal_table.log",
    benchmark:
        "results/benchmarks/modal_table/verification/modal_table.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "gearfault -v modal-table --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule mesh_phasing:
    localrule: True
    output:
        "results/verification/mesh_phasing.nc",
    params:
        cfg=params_file(stage_params("mesh_phasing")),
        schema=SCHEMA["mesh_phasing"],
    log:
        "logs/verification/mesh_phasing.log",
    benchmark:
        "results/benchmarks/mesh_phasing/verification/mesh_phasing.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "gearfault -v mesh-phasing --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"
