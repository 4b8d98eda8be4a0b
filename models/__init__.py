"""Training side of dsm (PyTorch): the DSM network, its variants, losses, data and training loop."""
