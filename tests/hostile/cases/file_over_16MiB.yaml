# A configuration file of 20 MB is refused before it is read.
# make: head -c 20000000 /dev/zero | tr '\0' '#' > {input}
# run: config {input}
# exit: 2
# message: larger than 16 MiB
