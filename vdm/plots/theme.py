"""One look for every figure, applied per figure (no global plotly state is touched)."""

from __future__ import annotations

import plotly.graph_objects as go

#: Colour of each output name, so a quantity looks the same on every screen.
OUTPUT_COLOURS = {
    "body": "#1f77b4",
    "pitch": "#d62728",
    "front_body": "#2ca02c",
    "rear_body": "#9467bd",
    "front_wheel": "#ff7f0e",
    "rear_wheel": "#8c564b",
    "front_road": "#7f7f7f",
    "rear_road": "#bcbd22",
    "front_suspension_deflection": "#17becf",
    "rear_suspension_deflection": "#e377c2",
    "front_tire_force": "#ff9896",
    "rear_tire_force": "#98df8a",
    "front_suspension_force": "#aec7e8",
    "rear_suspension_force": "#c5b0d5",
}

#: Short labels in the paper's notation (Fig. 1).
OUTPUT_LABELS = {
    "body": "y_v body (CG)",
    "pitch": "θ pitch",
    "front_body": "y_sd front body",
    "rear_body": "y_st rear body",
    "front_wheel": "y_rd front wheel",
    "rear_wheel": "y_rt rear wheel",
    "front_road": "y_pd front road",
    "rear_road": "y_pt rear road",
    "front_suspension_deflection": "y_sd − y_rd front susp. defl.",
    "rear_suspension_deflection": "y_st − y_rt rear susp. defl.",
    "front_tire_force": "F_T,rd front tyre force",
    "rear_tire_force": "F_T,rt rear tyre force",
    "front_suspension_force": "F_T,sd front susp. force",
    "rear_suspension_force": "F_T,st rear susp. force",
}

BASELINE_OPACITY = 0.35


def apply_theme(figure: go.Figure, *, height: int | None = None, title: str | None = None) -> go.Figure:
    """Apply the vdm look to ``figure`` in place and return it."""
    figure.update_layout(
        template="plotly_white",
        font=dict(family="Helvetica, Arial, sans-serif", size=13),
        margin=dict(l=60, r=20, t=50 if title else 20, b=50),
        legend=dict(orientation="h", yanchor="bottom", y=1.02, xanchor="left", x=0),
        hovermode="closest",
    )
    if height:
        figure.update_layout(height=height)
    if title:
        figure.update_layout(title=dict(text=title, x=0.01, font=dict(size=15)))
    return figure
