# Data stage: the synthetic default scene and the field preprocessing.


rule scene:
    output:
        DEFAULT_SCENE,
    params:
        scene=config["scene"],
    log:
        f"{RESULTS}/logs/scene.log",
    script:
        "../scripts/scene.py"


rule field:
    input:
        raster=RASTER,
    output:
        npz=FIELD,
        png=report(FIELD_PNG, caption="../report/field.rst", category="Field"),
    params:
        field=config["field"],
    log:
        f"{RESULTS}/logs/field.log",
    script:
        "../scripts/field.py"
