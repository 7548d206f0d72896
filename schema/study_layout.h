#pragma once
// Where the parts of a study sit in the document being decoded: a study file
// holds its boards at /boards/k, a run request its one board at /board and
// the shared settings under /scenario.
#include "error_list.h"

#include <cstddef>
#include <string>

namespace snowdem::schema {

struct StudyLayout {
    std::string scenario;     ///< pointer of the shared settings: "" in a study, "/scenario" in a run request
    bool single_board = false;  ///< the board is at /board (run request), not /boards/k

    std::string board(std::size_t k) const { return single_board ? "/board" : child_pointer("/boards", k); }
};

}  // namespace snowdem::schema
