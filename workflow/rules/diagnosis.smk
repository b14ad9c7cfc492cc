# Fault detection and localisation (thesis section 7.2): AR(inf) distance of each condition from the reference.


rule diagnosis_distance:
    input:
        ref=lambda w: f"results/fstar/{reference_condition()}_model.nc",
        model="results/fstar/{condition}_model.nc",
        tsa="results/tsa/{condition}.nc",
        sidebands="results/spectra/sidebands.nc",
    output:
        "results/diagnosis/{condition}_distance.nc",
    params:
        cfg=measured_params(),
        schema=SCHEMA["distance"],
    log:
        "logs/diagnosis/{condition}_distance.log",
    shell:
        "gearfault -v diagnosis distance --inputs {input.ref:q} {input.model:q} {input.tsa:q} {input.sidebands:q}"
        " --params {params.cfg:q} --out {output:q} > {log:q} 2>&1"


rule diagnosis_localization:
    input:
        expand("results/diagnosis/{condition}_distance.nc", condition=faulty_conditions()),
    output:
        nc="results/diagnosis/localization.nc",
        md="results/diagnosis/localization.md",
    params:
        cfg=measured_params(),
        schema=SCHEMA["localization"],
    log:
        "logs/diagnosis/localization.log",
    shell:
        "gearfault -v diagnosis localization --inputs {input:q} --params {params.cfg:q} --out {output.nc:q}"
        " --markdown {output.md:q} > {log:q} 2>&1"
