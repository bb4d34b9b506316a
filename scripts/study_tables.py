"""What the worked studies' table scripts share (security-summary.py, patrol-summary.py):
a study CSV's rows, and a mean with its 95% interval as text."""
import csv


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def interval(mean, low, high, digits):
    """`mean [low, high]` from a summary.csv's fields; "-" when the mean is empty."""
    if mean == "":
        return "-"
    text = f"{float(mean):.{digits}f}"
    if low != "":
        text += f" [{float(low):.{digits}f}, {float(high):.{digits}f}]"
    return text
