"""The large-scale SUMO evaluation of the paper (Section V): runs, sweeps, reports, plots."""
