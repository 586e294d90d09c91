"""Reading fix ave/chunk files."""
import numpy as np


def last_block(path):
    """Last block of a fix ave/chunk file as a 2-D array (rows: chunks; columns:
    chunk, coord..., count, values...). A block starts with 'step nchunks total'."""
    blocks = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            parts = line.split()
            if len(parts) == 3 and not blocks or (len(parts) == 3 and len(blocks[-1][1]) == blocks[-1][0]):
                blocks.append((int(parts[1]), []))
            elif blocks:
                blocks[-1][1].append([float(p) for p in parts])
    if not blocks or not blocks[-1][1]:
        raise ValueError(f"{path}: no fix ave/chunk data")
    return np.array(blocks[-1][1])
