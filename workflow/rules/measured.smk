# Measured-data path: recordings (synthetic rig by default), TSA, order spectra, CWT, per condition.
import re


wildcard_constraints:
    # only the configured conditions, so that results/spectra/sidebands.nc is never a "condition"
    condition="|".join(re.escape(c) for c in CFG["measured"]["conditions"]),


rule measured_recording:
    output:
        "results/rig/{condition}.nc",
    params:
        cfg=measured_params(),
        schema=SCHEMA["rig"],
    log:
        "logs/rig/{condition}.log",
    threads: 1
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
        schema=SCHEMA["tsa"],
    log:
        "logs/tsa/{condition}.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "gearfault -v measured tsa --inputs {input:q} --params {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule measured_spectra:
    input:
        "results/rig/{condition}.nc",
        "results/tsa/{condition}.nc",
    output:
        "results/spectra/{condition}.nc",
    params:
        cfg=measured_params(),
        schema=SCHEMA["spectra"],
    log:
        "logs/spectra/{condition}.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "gearfault -v measured spectra --inputs {input:q} --params {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule measured_sidebands:
    localrule: True
    input:
        expand("results/spectra/{condition}.nc", condition=CFG["measured"]["conditions"]),
    output:
        nc="results/spectra/sidebands.nc",
        md="results/spectra/sidebands.md",
    params:
        cfg=measured_params(),
        schema=SCHEMA["sidebands"],
    log:
        "logs/spectra/sidebands.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    shell:
        "gearfault -v measured sidebands --inputs {input:q} --params {params.cfg:q} --out {output.nc:q}"
        " --markdown {output.md:q} > {log:q} 2>&1"


rule measured_cwt:
    input:
        "results/tsa/{condition}.nc",
    output:
        "results/cwt/{condition}.nc",
    params:
        cfg=measured_params(),
        schema=SCHEMA["cwt"],
    log:
        "logs/cwt/{condition}.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "gearfault -v measured cwt --inputs {input:q} --params {params.cfg:q} --out {output:q} > {log:q} 2>&1"
