# Rerun recordings: one .rrd per case, read from the artefacts (a side channel: nothing reads them back).


rule recording_spur:
    localrule: True
    input:
        "results/spur/{case}.nc",
    output:
        "results/recordings/spur_{case}.rrd",
    wildcard_constraints:
        case="healthy|pitted|cracked",
    params:
        cfg=params_file(recording_params()),
    log:
        "logs/recordings/spur_{case}.log",
    benchmark:
        "results/benchmarks/recording_spur/recordings/spur_{case}.tsv",
    threads: 1
    resources:
        mem_mb=600,
        runtime=5,
    shell:
        "gearfault -v record spur --case spur_{wildcards.case} --inputs {input:q} --params-file {params.cfg:q}"
        " --out {output:q} > {log:q} 2>&1"


rule recording_planetary:
    localrule: True
    input:
        "results/planetary/{model}_{case}.nc",
    output:
        "results/recordings/planetary_{model}_{case}.rrd",
    wildcard_constraints:
        model="rotational|nonlinear",
        case="healthy|sun_crack|planet_crack",
    params:
        cfg=params_file(recording_params()),
    log:
        "logs/recordings/planetary_{model}_{case}.log",
    benchmark:
        "results/benchmarks/recording_planetary/recordings/planetary_{model}_{case}.tsv",
    threads: 1
    resources:
        mem_mb=600,
        runtime=5,
    shell:
        "gearfault -v record planetary --case planetary_{wildcards.model}_{wildcards.case} --inputs {input:q}"
        " --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule recording_measured:
    localrule: True
    input:
        measured_recording_inputs,
    output:
        "results/recordings/measured_{condition}.rrd",
    params:
        cfg=params_file(recording_params()),
    log:
        "logs/recordings/measured_{condition}.log",
    benchmark:
        "results/benchmarks/recording_measured/recordings/measured_{condition}.tsv",
    threads: 1
    resources:
        mem_mb=700,
        runtime=10,
    shell:
        "gearfault -v record measured --case measured_{wildcards.condition} --inputs {input:q}"
        " --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"
