// Gradient: none. Defines nothing, so no gradient code is compiled in; the
// mapper chooses it whenever no other module needs a gradient.
