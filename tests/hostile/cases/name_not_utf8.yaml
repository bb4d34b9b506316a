# Once: "got nothing": yaml-cpp reads a byte that is not UTF-8 as nothing.
# run: config {case}
# exit: 2
# message: {case}:6:12: not UTF-8 text (byte 0xE9): save the file as UTF-8
experiment:
  name: café latin-1
