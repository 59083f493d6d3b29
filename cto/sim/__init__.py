"""Independent re-simulation of plans: Lemke's LCP method, a Stewart–Trinkle time step and the replay checks."""
