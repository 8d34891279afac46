# Data stage: the synthetic default scene and the field preprocessing.
# Stages: scene, field (msgutil.stages.data; msgutil.data).
from msgutil.data import provenance


rule scene:
    input:
        choice=scene_choice,
    output:
        "{root}/scene/synthetic_lake.tif",
    log:
        "{root}/logs/scene.log",
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=500,
    params:
        config=params_for("scene"),
    script:
        "../scripts/scene.py"


rule field:
    input:
        raster=raster_of,
        checked=lambda w: provenance.inputs(raster_of(w)),
    output:
        npz="{root}/field/field.npz",
        png=report(
            "{root}/field/field.png", caption="../report/field.rst", category="Field"
        ),
    log:
        "{root}/logs/field.log",
    conda:
        ENV
    threads: BLAS_THREADS
    resources:
        mem_mb=1000,
    params:
        config=params_for("field"),
    script:
        "../scripts/field.py"
