"""Statistics of the collected cells: analysis (Table I, Wilcoxon), inference (bootstrap,
Holm), claims (each of the paper's claims, defined once) and frontier."""
