"""The window's and the renderer's colours, in a file with no Taichi: the panel and the energy chart's legend read
them in modules that `biyon doctor` imports before it knows whether Taichi starts."""

WHITE, BLACK = (1.0, 1.0, 1.0), (0.0, 0.0, 0.0)
RED, BLUE = (0.9, 0.05, 0.05), (0.05, 0.2, 0.95)
DUEL = (0.95, 0.5, 0.0)  # the duel's second scene: its lines, arrows and energy total
