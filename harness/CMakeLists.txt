# The layer above both the simulated world (sim/) and the product's node folders (components/):
# it runs the simulated world, as a DDS node (plant), or in one process with every node core
# (batch), and scores the product over generated rides (score). Every folder is listed: a
# missing one is a configure error, not a silently smaller build.
foreach(part plant batch score)
  add_subdirectory(${part})
endforeach()
