# Data stage: the synthetic default scene and the field preprocessing.


rule scene:
    output:
        DEFAULT_SCENE,
    log:
        f"{RESULTS}/logs/scene.log",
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
    params:
        field=config["field"],
    script:
        "../scripts/field.py"
