# A second document was silently ignored.
# run: config {case}
# exit: 2
# message: {case}:6:1: a second YAML document
dca: {cells: 10}
---
dca: {cells: 20}
