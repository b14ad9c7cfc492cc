# Measured-data path: recordings (synthetic rig by default), TSA, order spectra, CWT, per condition.


rule measured_recording:
    output:
        "results/rig/{condition}.nc",
    params:
        cfg=measured_params(),
    log:
        "logs/rig/{condition}.log",
    resources:
        mem_mb=1500,
        runtime=10,
    shell:
        "gearfault -v measured recording --condition {wildcards.condition} --params {params.cfg:q}"
        " --out {output:q} > {log:q} 2>&1"


rule measured_tsa:
    input:
        "results/rig/{condition}.nc",
    output:
        "results/tsa/{condition}.nc",
    params:
        cfg=measured_params(),
    log:
        "logs/tsa/{condition}.log",
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "gearfault -v measured tsa --inputs {input:q} --params {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule measured_spectra:
    input:
        "results/tsa/{condition}.nc",
    output:
        "results/spectra/{condition}.nc",
    params:
        cfg=measured_params(),
    log:
        "logs/spectra/{condition}.log",
    shell:
        "gearfault -v measured spectra --inputs {input:q} --params {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule measured_cwt:
    input:
        "results/tsa/{condition}.nc",
    output:
        "results/cwt/{condition}.nc",
    params:
        cfg=measured_params(),
    log:
        "logs/cwt/{condition}.log",
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "gearfault -v measured cwt --inputs {input:q} --params {params.cfg:q} --out {output:q} > {log:q} 2>&1"
