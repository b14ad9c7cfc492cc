# The side-by-side reproduction table: thesis, reference and gearfault values (results/reproduction.{md,html}).


rule reproduction:
    localrule: True
    input:
        reproduction_inputs(),
    output:
        md="results/reproduction.md",
        html="results/reproduction.html",
    log:
        "logs/reproduction.log",
    benchmark:
        "results/benchmarks/reproduction/reproduction.tsv",
    threads: 1
    resources:
        mem_mb=700,
        runtime=5,
    shell:
        "gearfault -v reproduction --inputs {input:q} --out {output.md:q} --html {output.html:q} > {log:q} 2>&1"
