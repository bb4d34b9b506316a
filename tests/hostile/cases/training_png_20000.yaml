# A small training PNG whose header says 20000 x 20000 was decoded whole (2.8 GB).
# make: printf '\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x4e\x20\x00\x00\x4e\x20\x08\x02\x00\x00\x00\x6c\x12\xd1\x6e\x00\x00\x00\x00\x49\x44\x41\x54' > {input}
# run: run {root}/experiments.yaml --set robot.vision.training_image={input} --duration 1 --out {out}
# exit: 2
# message: {input}: the PNG is 20000 x 20000 pixels: at most 16384 a side and 16777216 pixels are decoded
