# Figures drawn from artefacts.


rule figure_modes:
    localrule: True
    input:
        "results/verification/modal_table.nc",
    output:
        report(
            "results/figures/ch3/modes_N{n}.{ext}",
            caption="../report/figure_modes.rst",
            category="Chapter 3 — dynamic models",
        ),
    wildcard_constraints:
        n=r"\d+",
        ext=r"png|svg|pdf",
    params:
        cfg=params_file(figure_params()),
    log:
        "logs/figures/modes_N{n}_{ext}.log",
    benchmark:
        "results/benchmarks/figure_modes/figures/modes_N{n}_{ext}.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "gearfault figure-modes --input {input:q} --n-planets {wildcards.n} --out {output:q}"
        " --params-file {params.cfg:q} > {log:q} 2>&1"


rule figure_spur_stiffness:
    localrule: True
    input:
        "results/spur/mesh_stiffness.nc",
    output:
        report(
            "results/figures/ch3/spur_mesh_stiffness.{ext}",
            caption="../report/figure_spur_stiffness.rst",
            category="Chapter 3 — dynamic models",
        ),
    wildcard_constraints:
        ext=r"png|svg|pdf",
    params:
        cfg=params_file(figure_params()),
    log:
        "logs/figures/spur_mesh_stiffness_{ext}.log",
    benchmark:
        "results/benchmarks/figure_spur_stiffness/figures/spur_mesh_stiffness_{ext}.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "gearfault figure-spur stiffness --inputs {input:q} --out {output:q} --params-file {params.cfg:q} > {log:q} 2>&1"


rule figure_spur_case:
    localrule: True
    input:
        "results/spur/{case}.nc",
    output:
        report(
            "results/figures/ch3/spur_{case}.{ext}",
            caption="../report/figure_spur_case.rst",
            category="Chapter 3 — dynamic models",
        ),
    wildcard_constraints:
        case="healthy|pitted|cracked",
        ext=r"png|svg|pdf",
    params:
        cfg=params_file(figure_params()),
    log:
        "logs/figures/spur_{case}_{ext}.log",
    benchmark:
        "results/benchmarks/figure_spur_case/figures/spur_{case}_{ext}.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "gearfault figure-spur case --inputs {input:q} --out {output:q} --params-file {params.cfg:q} > {log:q} 2>&1"


rule figure_spur_comparison:
    localrule: True
    input:
        expand("results/spur/{case}.nc", case=CFG["spur"]["cases"]),
    output:
        report(
            "results/figures/ch3/spur_comparison.{ext}",
            caption="../report/figure_spur_comparison.rst",
            category="Chapter 3 — dynamic models",
        ),
    wildcard_constraints:
        ext=r"png|svg|pdf",
    params:
        cfg=params_file(figure_params()),
    log:
        "logs/figures/spur_comparison_{ext}.log",
    benchmark:
        "results/benchmarks/figure_spur_comparison/figures/spur_comparison_{ext}.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "gearfault figure-spur comparison --inputs {input:q} --out {output:q} --params-file {params.cfg:q} > {log:q} 2>&1"


rule figure_planetary_stiffness:
    localrule: True
    input:
        "results/planetary/rotational_{case}.nc",
    output:
        report(
            "results/figures/ch3/planetary_mesh_stiffness_{case}.{ext}",
            caption="../report/figure_planetary_stiffness.rst",
            category="Chapter 3 — dynamic models",
        ),
    wildcard_constraints:
        case="healthy|sun_crack|planet_crack",
        ext=r"png|svg|pdf",
    params:
        cfg=params_file(figure_params()),
    log:
        "logs/figures/planetary_mesh_stiffness_{case}_{ext}.log",
    benchmark:
        "results/benchmarks/figure_planetary_stiffness/figures/planetary_mesh_stiffness_{case}_{ext}.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "gearfault figure-planetary stiffness --inputs {input:q} --out {output:q} --params-file {params.cfg:q} > {log:q} 2>&1"


rule figure_planetary_case:
    localrule: True
    input:
        "results/planetary/{model}_{case}.nc",
    output:
        report(
            "results/figures/ch3/planetary_{model}_{case}.{ext}",
            caption="../report/figure_planetary_case.rst",
            category="Chapter 3 — dynamic models",
        ),
    wildcard_constraints:
        model="rotational|nonlinear",
        case="healthy|sun_crack|planet_crack",
        ext=r"png|svg|pdf",
    params:
        cfg=params_file(figure_params()),
    log:
        "logs/figures/planetary_{model}_{case}_{ext}.log",
    benchmark:
        "results/benchmarks/figure_planetary_case/figures/planetary_{model}_{case}_{ext}.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "gearfault figure-planetary case --inputs {input:q} --out {output:q} --params-file {params.cfg:q} > {log:q} 2>&1"


rule figure_planetary_comparison:
    localrule: True
    input:
        expand(
            "results/planetary/{model}_{case}.nc",
            model=CFG["planetary"]["models"],
            case=CFG["planetary"]["cases"],
        ),
    output:
        report(
            "results/figures/ch3/planetary_comparison.{ext}",
            caption="../report/figure_planetary_comparison.rst",
            category="Chapter 3 — dynamic models",
        ),
    wildcard_constraints:
        ext=r"png|svg|pdf",
    params:
        cfg=params_file(figure_params()),
    log:
        "logs/figures/planetary_comparison_{ext}.log",
    benchmark:
        "results/benchmarks/figure_planetary_comparison/figures/planetary_comparison_{ext}.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "gearfault figure-planetary comparison --inputs {input:q} --out {output:q} --params-file {params.cfg:q} > {log:q} 2>&1"


rule figure_planetary_validation:
    localrule: True
    input:
        "results/planetary/validation.nc",
    output:
        report(
            "results/figures/ch3/planetary_validation.{ext}",
            caption="../report/figure_planetary_validation.rst",
            category="Chapter 3 — dynamic models",
        ),
    wildcard_constraints:
        ext=r"png|svg|pdf",
    params:
        cfg=params_file(figure_params()),
    log:
        "logs/figures/planetary_validation_{ext}.log",
    benchmark:
        "results/benchmarks/figure_planetary_validation/figures/planetary_validation_{ext}.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "gearfault figure-planetary validation --inputs {input:q} --out {output:q} --params-file {params.cfg:q} > {log:q} 2>&1"


rule figure_measured_recording:
    localrule: True
    input:
        "results/rig/{condition}.nc",
    output:
        report(
            "results/figures/ch4/recording_{condition}.{ext}",
            caption="../report/figure_measured_recording.rst",
            category="Chapter 4 — measured data and spectra",
        ),
    wildcard_constraints:
        ext=r"png|svg|pdf",
    params:
        cfg=params_file(figure_params()),
    log:
        "logs/figures/recording_{condition}_{ext}.log",
    benchmark:
        "results/benchmarks/figure_measured_recording/figures/recording_{condition}_{ext}.tsv",
    threads: 1
    resources:
        mem_mb=600,
        runtime=5,
    shell:
        "gearfault figure-measured recording --inputs {input:q} --out {output:q} --params-file {params.cfg:q} > {log:q} 2>&1"


rule figure_measured_condition:
    localrule: True
    input:
        "results/tsa/{condition}.nc",
        "results/spectra/{condition}.nc",
        "results/cwt/{condition}.nc",
    output:
        report(
            "results/figures/ch4/measured_{condition}.{ext}",
            caption="../report/figure_measured_condition.rst",
            category="Chapter 6 — time-frequency analysis",
        ),
    wildcard_constraints:
        ext=r"png|svg|pdf",
    params:
        cfg=params_file(figure_params()),
    log:
        "logs/figures/measured_{condition}_{ext}.log",
    benchmark:
        "results/benchmarks/figure_measured_condition/figures/measured_{condition}_{ext}.tsv",
    threads: 1
    resources:
        mem_mb=600,
        runtime=5,
    shell:
        "gearfault figure-measured condition --inputs {input:q} --out {output:q} --params-file {params.cfg:q} > {log:q} 2>&1"


rule figure_measured_comparison:
    localrule: True
    input:
        "results/spectra/sidebands.nc",
        expand("results/spectra/{condition}.nc", condition=CFG["measured"]["conditions"]),
    output:
        report(
            "results/figures/ch4/spectra_comparison.{ext}",
            caption="../report/figure_measured_comparison.rst",
            category="Chapter 4 — measured data and spectra",
        ),
    wildcard_constraints:
        ext=r"png|svg|pdf",
    params:
        cfg=params_file(figure_params()),
    log:
        "logs/figures/spectra_comparison_{ext}.log",
    benchmark:
        "results/benchmarks/figure_measured_comparison/figures/spectra_comparison_{ext}.tsv",
    threads: 1
    resources:
        mem_mb=600,
        runtime=5,
    shell:
        "gearfault figure-measured comparison --inputs {input:q} --out {output:q} --params-file {params.cfg:q} > {log:q} 2>&1"


rule figure_fstar:
    localrule: True
    input:
        "results/fstar/{condition}_{kind}.nc",
    output:
        report(
            "results/figures/ch7/fstar_{kind}_{condition}.{ext}",
            caption="../report/figure_fstar.rst",
            category="Chapter 7 — FS-TAR models and fault detection",
        ),
    wildcard_constraints:
        kind="order_grid|model|psd",
        ext=r"png|svg|pdf",
    params:
        cfg=params_file(figure_params()),
        what=lambda w: {"order_grid": "grid", "model": "model", "psd": "psd"}[w.kind],
    log:
        "logs/figures/fstar_{kind}_{condition}_{ext}.log",
    benchmark:
        "results/benchmarks/figure_fstar/figures/fstar_{kind}_{condition}_{ext}.tsv",
    threads: 1
    resources:
        mem_mb=600,
        runtime=5,
    shell:
        "gearfault figure-fstar {params.what} --inputs {input:q} --out {output:q} --params-file {params.cfg:q} > {log:q} 2>&1"


rule figure_distance:
    localrule: True
    input:
        "results/diagnosis/{condition}_distance.nc",
        "results/diagnosis/localization.nc",
    output:
        report(
            "results/figures/ch7/distance_{condition}.{ext}",
            caption="../report/figure_distance.rst",
            category="Chapter 7 — FS-TAR models and fault detection",
        ),
    wildcard_constraints:
        ext=r"png|svg|pdf",
    params:
        cfg=params_file(figure_params()),
    log:
        "logs/figures/distance_{condition}_{ext}.log",
    benchmark:
        "results/benchmarks/figure_distance/figures/distance_{condition}_{ext}.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "gearfault figure-fstar distance --inputs {input:q} --out {output:q} --params-file {params.cfg:q} > {log:q} 2>&1"


rule figure_detection_study:
    localrule: True
    input:
        "results/diagnosis/detection_study.nc",
    output:
        report(
            "results/figures/ch7/detection_study_{what}.{ext}",
            caption="../report/figure_detection_study.rst",
            category="Chapter 7 — FS-TAR models and fault detection",
        ),
    wildcard_constraints:
        what="roc|auc",
        ext=r"png|svg|pdf",
    params:
        cfg=params_file(figure_params()),
    log:
        "logs/figures/detection_study_{what}_{ext}.log",
    benchmark:
        "results/benchmarks/figure_detection_study/figures/detection_study_{what}_{ext}.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "gearfault figure-study {wildcards.what} --inputs {input:q} --out {output:q} --params-file {params.cfg:q}"
        " > {log:q} 2>&1"


rule figure_gallery:
    localrule: True
    input:
        figure_targets(),
    output:
        "results/figures/gallery.md",
    params:
        cfg=params_file(gallery_params()),
    log:
        "logs/figures/gallery.log",
    benchmark:
        "results/benchmarks/figure_gallery/figures/gallery.tsv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    shell:
        "gearfault figure-gallery --inputs {input:q} --out {output:q} --params-file {params.cfg:q} > {log:q} 2>&1"
