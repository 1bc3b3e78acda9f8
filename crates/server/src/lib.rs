//! semcell-server: HTTP API and web GUI for semcell (axum).
