//! semcell-eval: Evaluation: COCO detection AP, segmentation PA/mPA/mIoU/fwIoU, timing trials and plots.
