# OSMesa off-screen frames and PNG charts of a run (issue 4).
add_library(snowdem_render INTERFACE)
