"""Pure force functions of (state, parameters), SI."""
