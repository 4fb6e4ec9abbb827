# The Python the tools run with: the system's (matplotlib and numpy come from Debian's python3 packages).
set(python /usr/bin/python3)
if(NOT EXISTS ${python})
  set(python python3)
endif()
