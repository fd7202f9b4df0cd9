# geometry: see DESIGN.md
