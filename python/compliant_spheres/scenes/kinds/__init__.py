"""One folder per scene kind (its __init__ defines KIND); periodic_column.py and static_bed.py are
what the 1-D kinds share."""
