// The named parameters of Quad_domains, in CGAL's X-macro form: (tag type, tag value, function).
// Included several times by parameters.h with different definitions of the macro.
QUAD_DOMAINS_add_named_parameter(drift_weight_t, drift_weight, drift_weight)
QUAD_DOMAINS_add_named_parameter(feature_handling_t, feature_handling, feature_handling)
QUAD_DOMAINS_add_named_parameter(field_direction_t, field_direction, field_direction_map)
QUAD_DOMAINS_add_named_parameter(max_moves_t, max_moves, max_moves)
QUAD_DOMAINS_add_named_parameter(moves_per_cycle_t, moves_per_cycle, moves_per_cycle)
QUAD_DOMAINS_add_named_parameter(time_limit_t, time_limit, time_limit)
QUAD_DOMAINS_add_named_parameter(opening_scan_t, opening_scan, opening_scan)
QUAD_DOMAINS_add_named_parameter(configuration_memory_t, configuration_memory, configuration_memory)
QUAD_DOMAINS_add_named_parameter(cycle_visitor_t, cycle_visitor, cycle_visitor)
QUAD_DOMAINS_add_named_parameter(progress_t, progress, progress)
