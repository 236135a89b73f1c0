foreach(example extract_separatrix_graph simplify_quad_domain quad_remesh creases_frozen_vs_snapped own_property_maps)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE Quad_domains::Quad_domains)
  if(BUILD_TESTING)
    add_test(NAME example_${example} COMMAND ${example})
  endif()
endforeach()

# With the shared meshes: the remesh of a real mesh, and creases that freezing keeps.
set(fandisk "${QUAD_DOMAINS_DATA_DIR}/quad/fandisk_quad.off")
if(BUILD_TESTING AND EXISTS "${fandisk}")
  add_test(NAME example_quad_remesh_fandisk COMMAND quad_remesh "${fandisk}" fandisk_remesh)
  add_test(NAME example_creases_frozen_vs_snapped_fandisk COMMAND creases_frozen_vs_snapped "${fandisk}" 30)
endif()
