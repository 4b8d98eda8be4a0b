"""The classical candidate: OpenCV StereoSGBM with its holes filled, which the default model's refine graph reads
beside its own disparity (``contract.SGBM``)."""
