"""`render.py scene`: Fig. 4, every scene from above (a grid when more than one)."""

import numpy as np

from .draw import draw_scene_top, save, scene_axes, small_labels


def fig_scene(geos, out, dpi):
    """Fig. 4: every scene from above (a grid when more than one)."""
    fig, axes = scene_axes(len(geos), "scene")
    for i, (ax, g) in enumerate(zip(axes, geos)):
        draw_scene_top(ax, g, legend=(i == 0))
        ax.set_title(g["scene"], fontsize=10)
    if len(geos) > 1:
        # One frame for all, so that the scenes compare at a glance.
        lims = np.array([[*ax.get_xlim(), *ax.get_ylim()] for ax in axes[:len(geos)]])
        for ax in axes[:len(geos)]:
            ax.set_xlim(lims[:, 0].min(), lims[:, 1].max())
            ax.set_ylim(lims[:, 2].min(), lims[:, 3].max())
            small_labels(ax)
    fig.tight_layout()
    return save(fig, out, dpi)
