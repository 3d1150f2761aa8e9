"""The paper's case 1: single-phase granular flow in a vertical channel."""
