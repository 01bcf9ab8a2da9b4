// Gradient: none. Defines nothing, so no gradient code is compiled in.
