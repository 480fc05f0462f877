# io targets
