sphere { 0, 1 normal { bumps 0.4 bump_sise 2 } }
