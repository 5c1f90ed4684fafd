// Placeholder: written by the sweep/design-search work (issue 3).
