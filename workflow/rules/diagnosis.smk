# Fault detection and localisation (thesis section 7.2): AR(inf) distance of each condition from the reference.


rule diagnosis_distance:
    input:
        ref=lambda w: f"results/{w.prefix}fstar/{reference_condition()}_model.nc",
        model="results/{prefix}fstar/{condition}_model.nc",
        tsa="results/{prefix}tsa/{condition}.nc",
        sidebands="results/{prefix}spectra/sidebands.nc",
        ref_tsa=lambda w: f"results/{w.prefix}tsa/{reference_condition()}.nc",
    output:
        "results/{prefix}diagnosis/{condition}_distance.nc",
    params:
        cfg=lambda w: params_file(condition_params(w.prefix, w.condition)),
        schema=SCHEMA["distance"],
    log:
        "logs/{prefix}diagnosis/{condition}_distance.log",
    benchmark:
        "results/benchmarks/diagnosis_distance/{prefix}diagnosis/{condition}_distance.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    shell:
        "gearfault -v diagnosis distance --inputs {input.ref:q} {input.model:q} {input.tsa:q} {input.sidebands:q}"
        " {input.ref_tsa:q}"
        " --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule diagnosis_localization:
    localrule: True
    input:
        lambda w: expand(f"results/{w.prefix}diagnosis/{{condition}}_distance.nc", condition=faulty_conditions()),
    output:
        nc="results/{prefix}diagnosis/localization.nc",
        md="results/{prefix}diagnosis/localization.md",
    params:
        cfg=lambda w: params_file(measured_params(w.prefix)),
        schema=SCHEMA["localization"],
    log:
        "logs/{prefix}diagnosis/localization.log",
    benchmark:
        "results/benchmarks/diagnosis_localization/{prefix}diagnosis/localization.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "gearfault -v diagnosis localization --inputs {input:q} --params-file {params.cfg:q} --out {output.nc:q}"
        " --markdown {output.md:q} > {log:q} 2>&1"


# Detection calibrated on the healthy recordings (measured.reference_conditions): their segments give every
# statistic's null distribution; each other condition gets p-values and a decision at detection.pfa.


rule detection_calibration:
    input:
        lambda w: expand(f"results/{w.prefix}rig/{{condition}}.nc", condition=healthy_conditions()),
    output:
        "results/{prefix}diagnosis/calibration.nc",
    params:
        cfg=lambda w: params_file(calibration_params(w.prefix)),
        schema=SCHEMA["calibration"],
    log:
        "logs/{prefix}diagnosis/calibration.log",
    benchmark:
        "results/benchmarks/detection_calibration/{prefix}diagnosis/calibration.tsv",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    shell:
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads} MKL_NUM_THREADS={threads}"
        " gearfault -v detection calibration --inputs {input:q} --params-file {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule detection_assessment:
    input:
        cal="results/{prefix}diagnosis/calibration.nc",
        rec="results/{prefix}rig/{condition}.nc",
    output:
        "results/{prefix}diagnosis/{condition}_detection.nc",
    params:
        cfg=lambda w: params_file(condition_params(w.prefix, w.condition, detection=True)),
        schema=SCHEMA["assessment"],
    log:
        "logs/{prefix}diagnosis/{condition}_detection.log",
    benchmark:
        "results/benchmarks/detection_assessment/{prefix}diagnosis/{condition}_detection.tsv",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=20,
    shell:
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads} MKL_NUM_THREADS={threads}"
        " gearfault -v detection assessment --inputs {input.cal:q} {input.rec:q} --params-file {params.cfg:q}"
        " --out {output:q} > {log:q} 2>&1"


rule detection_table:
    localrule: True
    input:
        cal="results/{prefix}diagnosis/calibration.nc",
        rows=lambda w: expand(f"results/{w.prefix}diagnosis/{{condition}}_detection.nc", condition=assessed_conditions()),
    output:
        nc="results/{prefix}diagnosis/detection.nc",
        md="results/{prefix}diagnosis/detection.md",
    params:
        cfg=lambda w: params_file(detection_params(w.prefix)),
        schema=SCHEMA["detection"],
    log:
        "logs/{prefix}diagnosis/detection.log",
    benchmark:
        "results/benchmarks/detection_table/{prefix}diagnosis/detection.tsv",
    threads: 1
    resources:
        mem_mb=800,
        runtime=5,
    shell:
        "gearfault -v detection table --inputs {input.cal:q} {input.rows:q} --params-file {params.cfg:q}"
        " --out {output.nc:q} --markdown {output.md:q} > {log:q} 2>&1"


rule detection_trend:
    localrule: True
    input:
        cal="results/{prefix}diagnosis/calibration.nc",
        rows=lambda w: expand(f"results/{w.prefix}diagnosis/{{condition}}_detection.nc", condition=assessed_conditions()),
    output:
        nc="results/{prefix}diagnosis/trend.nc",
        md="results/{prefix}diagnosis/trend.md",
        fig=f"results/{{prefix}}figures/ch7/trend.{FIG_EXT}",
    params:
        cfg=lambda w: params_file(trend_params(w.prefix)),
        schema=SCHEMA["trend"],
    log:
        "logs/{prefix}diagnosis/trend.log",
    benchmark:
        "results/benchmarks/detection_trend/{prefix}diagnosis/trend.tsv",
    threads: 1
    resources:
        mem_mb=800,
        runtime=5,
    shell:
        "gearfault -v detection trend --inputs {input.cal:q} {input.rows:q} --params-file {params.cfg:q}"
        " --out {output.nc:q} --markdown {output.md:q} --figure {output.fig:q} > {log:q} 2>&1"


# The detection study and sweeps (config/sweep.yaml): one healthy-reference job per (SNR, fluctuation)
# cell, record jobs of at most detection_study.chunk_records records that read their cell's reference, run side by
# side, then the summary. BLAS is pinned to the job's threads so that two jobs do not oversubscribe two cores.


rule study_reference:
    output:
        "results/{prefix}diagnosis/study/{cell}-reference.nc",
    wildcard_constraints:
        cell=r"c\d+",
    params:
        cfg=lambda w: params_file(study_params(jobs=True, prefix=w.prefix)),
        schema=SCHEMA["study_reference"],
    log:
        "logs/{prefix}diagnosis/study/{cell}-reference.log",
    benchmark:
        "results/benchmarks/study_reference/{prefix}diagnosis/study/{cell}-reference.tsv",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads} MKL_NUM_THREADS={threads}"
        " gearfault -v study reference --job {wildcards.cell}-reference --params-file {params.cfg:q} --out {output:q}"
        " > {log:q} 2>&1"


rule study_job:
    input:
        reference=lambda w: f"results/{w.prefix}diagnosis/study/{w.job.split('-', 1)[0]}-reference.nc",
    output:
        "results/{prefix}diagnosis/study/{job}.nc",
    wildcard_constraints:
        job=r"c\d+-(healthy|planet|sun|ring)-\d+",
    params:
        cfg=lambda w: params_file(study_params(jobs=True, prefix=w.prefix)),
        schema=SCHEMA["study_job"],
    log:
        "logs/{prefix}diagnosis/study/{job}.log",
    benchmark:
        "results/benchmarks/study_job/{prefix}diagnosis/study/{job}.tsv",
    threads: 1
    resources:
        mem_mb=1100,
        runtime=30,
    shell:
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads} MKL_NUM_THREADS={threads}"
        " gearfault -v study job --job {wildcards.job} --reference {input.reference:q} --params-file {params.cfg:q}"
        " --out {output:q} > {log:q} 2>&1"


rule detection_study:
    input:
        jobs=lambda w: expand(f"results/{w.prefix}diagnosis/study/{{job}}.nc", job=study_job_names(w.prefix)),
        # the comparison study (detection_study.compare), set beside this one in the markdown
        compare=lambda w: [] if w.prefix or not compare_study_prefix()
        else [f"results/{compare_study_prefix()}diagnosis/detection_study.nc"],
    output:
        nc="results/{prefix}diagnosis/detection_study.nc",
        md="results/{prefix}diagnosis/detection_study.md",
    params:
        cfg=lambda w: params_file(study_params(prefix=w.prefix)),
        schema=SCHEMA["study"],
        compare=lambda w, input: f"--compare {input.compare[0]}" if input.compare else "",
    log:
        "logs/{prefix}diagnosis/detection_study.log",
    benchmark:
        "results/benchmarks/detection_study/{prefix}diagnosis/detection_study.tsv",
    threads: 1
    resources:
        mem_mb=700,
        runtime=20,
    shell:
        "gearfault -v study summary --inputs {input.jobs:q} --params-file {params.cfg:q} {params.compare}"
        " --out {output.nc:q} --markdown {output.md:q} > {log:q} 2>&1"


# `snakemake -c2 --configfile config/sweep.yaml --directory runs/sweep -- study`: the study (or a sweep) alone.
rule study:
    localrule: True
    input:
        study_targets(),


# The blind trial of the calibrated detection (blind_trial): each rig's gearbox hides its sensor angle, every record
# starts at a random carrier angle and speed; every rig's baseline calibrates, every rig's records are assessed.
# Not in `all` unless blind_trial.enabled: `make blind-trial` (or `snakemake -c2 blind_trial`) runs it.
rule blind_trial:
    output:
        nc=BLIND_TRIAL_TARGETS[0],
        md=BLIND_TRIAL_TARGETS[1],
    params:
        cfg=lambda w: params_file(blind_trial_params()),
        schema=SCHEMA["blind_trial"],
    log:
        "logs/diagnosis/blind_trial.log",
    benchmark:
        "results/benchmarks/blind_trial/diagnosis/blind_trial.tsv",
    threads: 1
    resources:
        # one later record in memory at a time: a dynamic-rig record's simulation peaks at 680 MB
        mem_mb=1400,
        runtime=60,
    shell:
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads} MKL_NUM_THREADS={threads}"
        " gearfault -v blind-trial --params-file {params.cfg:q} --out {output.nc:q} --markdown {output.md:q}"
        " > {log:q} 2>&1"
