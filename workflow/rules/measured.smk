# Measured-data path: recordings (synthetic rig by default), TSA, order spectra, CWT, per condition.
import re


wildcard_constraints:
    # only the configured conditions, so that results/spectra/sidebands.nc is never a "condition"
    condition="|".join(re.escape(c) for c in CFG["measured"]["conditions"]),
    # empty for the measured chain; comparison/<rig>/ for the same chain on another synthetic rig (reproduction)
    prefix="(comparison/(dynamic|analytic)/)?",


rule measured_recording:
    input:
        recording_file,
    output:
        "results/{prefix}rig/{condition}.nc",
    params:
        cfg=lambda w: params_file(condition_params(w.prefix, w.condition)),
        schema=SCHEMA["rig"],
    log:
        "logs/{prefix}rig/{condition}.log",
    benchmark:
        "results/benchmarks/measured_recording/{prefix}rig/{condition}.tsv",
    threads: 1
    resources:
        mem_mb=1300,
        runtime=10,
    shell:
        "gearfault -v measured recording --condition {wildcards.condition} --params-file {params.cfg:q}"
        " --out {output:q} > {log:q} 2>&1"


rule measured_tsa:
    localrule: True
    input:
        "results/{prefix}rig/{condition}.nc",
    output:
        "results/{prefix}tsa/{condition}.nc",
    params:
        cfg=lambda w: params_file(condition_params(w.prefix, w.condition)),
        schema=SCHEMA["tsa"],
    log:
        "logs/{prefix}tsa/{condition}.log",
    benchmark:
        "results/benchmarks/measured_tsa/{prefix}tsa/{condition}.tsv",
    threads: 1
    resources:
        mem_mb=800,
        runtime=10,
    shell:
        "gearfault -v measured tsa --inputs {input:q} --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule measured_spectra:
    localrule: True
    input:
        "results/{prefix}rig/{condition}.nc",
        "results/{prefix}tsa/{condition}.nc",
    output:
        "results/{prefix}spectra/{condition}.nc",
    params:
        cfg=lambda w: params_file(condition_params(w.prefix, w.condition)),
        schema=SCHEMA["spectra"],
    log:
        "logs/{prefix}spectra/{condition}.log",
    benchmark:
        "results/benchmarks/measured_spectra/{prefix}spectra/{condition}.tsv",
    threads: 1
    resources:
        mem_mb=700,
        runtime=10,
    shell:
        "gearfault -v measured spectra --inputs {input:q} --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule measured_sidebands:
    localrule: True
    input:
        lambda w: expand(f"results/{w.prefix}spectra/{{condition}}.nc", condition=CFG["measured"]["conditions"]),
    output:
        nc="results/{prefix}spectra/sidebands.nc",
        md="results/{prefix}spectra/sidebands.md",
    params:
        cfg=lambda w: params_file(measured_params(w.prefix)),
        schema=SCHEMA["sidebands"],
    log:
        "logs/{prefix}spectra/sidebands.log",
    benchmark:
        "results/benchmarks/measured_sidebands/{prefix}spectra/sidebands.tsv",
    threads: 1
    resources:
        mem_mb=700,
        runtime=5,
    shell:
        "gearfault -v measured sidebands --inputs {input:q} --params-file {params.cfg:q} --out {output.nc:q}"
        " --markdown {output.md:q} > {log:q} 2>&1"


rule measured_cwt:
    input:
        "results/tsa/{condition}.nc",
    output:
        "results/cwt/{condition}.nc",
    params:
        cfg=lambda w: params_file(condition_params("", w.condition)),
        schema=SCHEMA["cwt"],
    log:
        "logs/cwt/{condition}.log",
    benchmark:
        "results/benchmarks/measured_cwt/cwt/{condition}.tsv",
    threads: 1
    resources:
        mem_mb=900,
        runtime=10,
    shell:
        "gearfault -v measured cwt --inputs {input:q} --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"
