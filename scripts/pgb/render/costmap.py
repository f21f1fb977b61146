"""`render.py costmap`: the start-cost map u_R*, least over headings, as a heat map."""

from .draw import draw_map, draw_scene_top, save, scene_axes, small_labels, table_zoom


def fig_costmap(geos, out, dpi):
    """u_R*, least over headings, as a heat map; grey: not reachable by pushing; black: obstacles."""
    fig, axes = scene_axes(len(geos), "costmap")
    vmax = max(g["map"]["max_cost_m"] for g in geos) or 1.0
    im = None
    for ax, g in zip(axes, geos):
        draw_scene_top(ax, g, robot=False, goal=False, zoom=table_zoom(g, 0.04), legend=False)
        im = draw_map(ax, g["map"])
        im.set_clim(0.0, vmax)
        am = g["map"].get("argmin")
        if am:
            ax.plot(am["pose"][0], am["pose"][1], "*", color="gold", mec="k", ms=11, zorder=12)
        reach = g["map"]["reachable_cells"] / max(1, g["map"]["nx"] * g["map"]["ny"])
        ax.set_title(f"{g['scene']}: {100 * reach:.0f} % of the cells reachable", fontsize=9)
        small_labels(ax)
    label = ("u_R*, least over headings (m of pushing); grey: not reachable; black: obstacle cells; "
             "star: o*; green: the start")
    if len(geos) > 1:
        fig.tight_layout(rect=(0, 0.075, 1, 1))
        cax = fig.add_axes([0.15, 0.045, 0.7, 0.012])
        cb = fig.colorbar(im, cax=cax, orientation="horizontal")
        cb.set_label(label, fontsize=8)
        cb.ax.tick_params(labelsize=7)
    else:
        fig.colorbar(im, ax=axes[0], shrink=0.8, label="u_R* (m of pushing)")
        axes[0].set_title(axes[0].get_title() + "\ngrey: not reachable; black: obstacle cells; star: o*", fontsize=9)
        fig.tight_layout()
    return save(fig, out, dpi)
