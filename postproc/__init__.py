"""Post-processing of the package's LIGGGHTS runs (numpy, pandas, matplotlib)."""
