"""The one libsumo world (one simulation per process) that the evaluation and the demo drive."""
