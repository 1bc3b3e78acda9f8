//! semcell-io: Input and output for semcell: images, intrinsics, RGB-D datasets (TUM, 3DMatch, Redwood), PLY and PCD, atomic writes.
