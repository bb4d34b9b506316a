%YAML:1.
    os: 4
ot--1
stoK