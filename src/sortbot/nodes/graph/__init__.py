"""The Fig. 2 nodes (and the simulated world), one module each."""
