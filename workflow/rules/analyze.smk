# Table I and the handshake statistics from the collected cells.


rule table:
    input:
        cells=COLLECTED,
    output:
        csv=report(TABLES[0], caption="../report/table.rst", category="Table I"),
        md=TABLES[1],
        tex=TABLES[2],
    log:
        f"{RESULTS}/logs/table.log",
    conda:
        ENV
    script:
        "../scripts/table.py"


rule stats:
    input:
        cells=COLLECTED,
    output:
        report(STATS, caption="../report/stats.rst", category="Handshake"),
    log:
        f"{RESULTS}/logs/stats.log",
    conda:
        ENV
    script:
        "../scripts/stats.py"
