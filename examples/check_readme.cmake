# SPDX-License-Identifier: MIT
# Fails unless README contains SNIPPET's text verbatim (so the README's code compiles).
file(READ ${README} readme)
file(READ ${SNIPPET} snippet)
string(FIND "${readme}" "${snippet}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "README.md does not quote ${SNIPPET} verbatim; paste the file into the README")
endif()
