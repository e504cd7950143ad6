#pragma once
// What the lines table and the inspector say of a seam's joint and fit-up: the
// welder's questions (which joint, is there a gap, a tack, weld metal already?).
#include <QString>

#include "edit/line_set.h"

namespace seamline::app {

// "fillet", "inside corner", "lap", "butt", ...; empty for a line drawn by hand.
QString jointText(const edit::EditableLine& line);
// "gap 3.0 mm, high-low 1.0 mm, weld 8.0 mm, 2 tacks", "clean" when none of
// them; empty for a line drawn by hand.
QString fitUpText(const edit::EditableLine& line);
// The joint's kind in words with the classification's confidence, for tooltips.
QString jointToolTip(const edit::EditableLine& line);

}  // namespace seamline::app
