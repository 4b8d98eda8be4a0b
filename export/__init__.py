"""Export of the PyTorch DSM network to the three ONNX graphs of the contract (dsm_infer.contract)."""
