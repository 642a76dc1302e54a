//! semdyn's fuzz targets (see `fuzz/README.md`).

pub mod targets;
