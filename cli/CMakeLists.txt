# cli targets
