"""Export of the PyTorch DSM network to the three ONNX graphs of the contract (dsm_infer.contract)."""

#: Sizes of the parity check: a small one and the KITTI size padded to the stride (torch-free, so the
#: command's help can show them).
PARITY_SIZES: tuple[tuple[int, int], ...] = ((128, 320), (384, 1248))
