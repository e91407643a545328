"""The operators' live view of the DT: stream messages, serving shell, page assets."""
