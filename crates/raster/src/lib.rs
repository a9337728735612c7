//! shadelab-raster (work in progress: see its issue).
