# Entry point at the repository root: `snakemake` from here runs the workflow, which is
# workflow/Snakefile (the layout of the Snakemake workflow catalog). The workflow
# profile is found through profiles/ -> workflow/profiles (Snakemake looks for
# profiles/default beside the Snakefile and in the working directory).


include: "workflow/Snakefile"


# An included file's default target does not carry over to the includer: name it here.
workflow.default_target = "all"
