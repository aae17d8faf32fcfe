// The viewer page's HTML, style and script, with @TITLE@ and @DATA@ (the
// page's JSON) to fill in.
#pragma once

namespace ltl2cbf::view {

extern const char* const kViewerPage;

}  // namespace ltl2cbf::view
