#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace bumpview::testing {

/// The world paths of ../shared/corpus/MANIFEST.tsv (second column), relative to
/// BUMPVIEW_CORPUS_DIR, in file order; empty when the manifest cannot be read.
inline std::vector<std::string> corpusManifestPaths() {
    std::ifstream manifest{std::string{BUMPVIEW_CORPUS_DIR} + "/MANIFEST.tsv"};
    std::vector<std::string> paths;
    std::string line;
    std::getline(manifest, line);  // header
    while (std::getline(manifest, line)) {
        std::istringstream columns{line};
        std::string id, path;
        if (std::getline(columns, id, '\t') && std::getline(columns, path, '\t')) paths.push_back(path);
    }
    return paths;
}

}  // namespace bumpview::testing
