//! semcell-recon: Offline survey and online reconstruction of a work cell, the cell store, the long-lived engine and the synthetic work cell.
