# Data stage: the synthetic default scene and the field preprocessing.


rule scene:
    output:
        SCENE,
    log:
        f"{RESULTS}/logs/scene.log",
    conda:
        ENV
    params:
        scene=config["scene"],
    script:
        "../scripts/scene.py"


rule field:
    input:
        raster=RASTER,
    output:
        npz=FIELD,
        png=report(FIELD_PNG, caption="../report/field.rst", category="Field"),
    log:
        f"{RESULTS}/logs/field.log",
    conda:
        ENV
    params:
        field=config["field"],
    script:
        "../scripts/field.py"
