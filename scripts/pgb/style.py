"""Colours shared by the statistics figures (figures.py) and the pictures (render/)."""

ALGORITHM_COLORS = {
    "reconfiguration_chomp": "#1b7837",
    "pregrasp_chomp": "#2166ac",
    "startset_chomp": "#b2182b",
    "best_of": "#762a83",
}
