"""Working resolution for region finding: coarsening keeps walls closed, labels come back to
every fine free cell."""

import numpy as np

from romap.grids import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from romap.grids.coarse import coarsen, coarsening_factor, refine_labels
from romap.segment_map import NO_REGION


def test_factor_keeps_cells_at_most_the_working_size() -> None:
    assert [coarsening_factor(r) for r in (0.02, 0.025, 0.04, 0.05, 0.1, 0.2)] == [5, 4, 2, 2,
                                                                                  1, 1]


def test_coarse_cells_occupied_first_then_free() -> None:
    cells = np.full((4, 5), UNKNOWN, dtype=np.int8)
    cells[0, 0] = FREE
    cells[0, 1] = OCCUPIED          # block (0, 0) holds both: occupied
    cells[2, 2] = FREE              # block (1, 1): free
    cells[3, 4] = FREE              # partial block at the right edge: free
    coarse = coarsen(OccupancyGrid(cells, 0.05, (1.0, 2.0)), 2)
    assert coarse.resolution == 0.1 and coarse.origin == (1.0, 2.0)
    assert coarse.cells.tolist() == [[OCCUPIED, UNKNOWN, UNKNOWN], [UNKNOWN, FREE, FREE]]
    assert coarsen(OccupancyGrid(cells, 0.1), 1).cells is not None


def test_refined_labels_cover_every_free_cell() -> None:
    fine = np.full((4, 4), FREE, dtype=np.int8)
    fine[:, 2] = OCCUPIED
    coarse_labels = np.array([[3, NO_REGION], [3, 5]])  # top-right block lost its label
    out = refine_labels(coarse_labels, OccupancyGrid(fine, 0.05), 2)
    assert np.all(out[:, 2] == NO_REGION)
    assert np.all(out[:, :2] == 3)
    assert out[2, 3] == 5 and out[3, 3] == 5 and out[1, 3] == 5  # nearest labelled: (2, 3)
    assert out[0, 3] in (3, 5)  # equally near to both
