#pragma once

#include <filesystem>
#include <vector>

namespace somod {

// Where somod's installed data is: hands/, actions/, actors/, schema/ and templates/, installed
// in share/somod and staged the same way in a build tree (build/X/share/somod beside
// build/X/bin). The places, in the order they are tried:
//   1. $SOMOD_RESOURCES, when set and not empty;
//   2. share/somod beside the running program's bin/ folder (an installed or built somod,
//      wherever its prefix was moved to);
//   3. the data folder of the prefix somod was configured for (a program of another project
//      that embeds the installed libraries).
// Never the source tree: an installed somod reads only what it installed.
std::vector<std::filesystem::path> resourceFolderCandidates();

// The first candidate that exists; when none does, the first candidate, so that what fails to
// load from it names a folder a user can act on.
std::filesystem::path resourceFolder();

}  // namespace somod
