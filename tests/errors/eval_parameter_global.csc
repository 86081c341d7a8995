global_settings { assumed_gamma 1 max_trace_levle 8 }
