# A tree with one upward include (a solver header that includes io), for the test that the layer check
# refuses it: copies the layer check's inputs that matter into OUT and adds the offending header.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/include/sphflume/solver ${OUT}/include/sphflume/io)
file(WRITE ${OUT}/include/sphflume/io/scene.hpp "#pragma once\nstruct Scene {};\n")
file(WRITE ${OUT}/include/sphflume/solver/rates.hpp "#pragma once\n#include \"sphflume/io/scene.hpp\"\n")
execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${OUT} -P ${CHECK} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "the layer check accepted solver/rates.hpp including io/scene.hpp")
endif()
if(NOT err MATCHES "include/sphflume/solver/rates.hpp \\(solver\\): includes sphflume/io/, a layer above it")
  message(FATAL_ERROR "the layer check failed without naming the upward include:\n${err}")
endif()
message(STATUS "refused, naming the file and the layer: ${err}")
