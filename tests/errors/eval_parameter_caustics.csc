global_settings { caustics { density 2e4 min_pwoer 1e-3 } }
