#pragma once
// A skull's anatomical frame (+X the subject's left, +Y up, +Z anterior) from its named dowels, for
// orienting views when the skull file lies in some scanner frame.

#include <optional>

#include "core/anatomical_frame.h"
#include "core/types.h"
#include "forensic/dowel.h"

namespace likeness::forensic {

// Left: the mean of the `<point>-l` minus `<point>-r` pairs; up: from the chin (mental-eminence,
// beneath-chin, pogonion, gnathion) to the brow (supraglabella, glabella, nasion, ophryon), made orthogonal
// to left; anterior = left × up. Returns the frame (its rotation's rows: left, up, anterior; no translation),
// or nothing without a bilateral pair, a brow and a chin point.
std::optional<AnatomicalFrame> anatomicalFrameFromDowels(const DowelSet& dowels);

}  // namespace likeness::forensic
