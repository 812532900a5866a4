#pragma once
// A skull's anatomical frame (+X the subject's left, +Y up, +Z anterior) from its named dowels, for
// orienting views and methods when the skull file lies in some scanner frame, also on incomplete skulls.

#include <optional>
#include <string>

#include "core/anatomical_frame.h"
#include "core/types.h"
#include "forensic/dowel.h"

namespace likeness::forensic {

// The frame and what set its up axis: the name of the rule of kUpRules (anatomical_frame.cpp) used.
struct DowelOrientation {
    AnatomicalFrame frame;
    std::string upFrom;  // "chin", "Frankfurt", "upper teeth" or "Frankfurt (arch roots)"
};

// Left: the mean of the `<point>-l` minus `<point>-r` pairs. Up, by the first rule whose dowels are there:
// from the chin (mental-eminence, beneath-chin, pogonion, gnathion) to the brow (supraglabella, glabella,
// nasion, ophryon); the normal of the Frankfurt horizontal (porion, orbitale); from the upper teeth
// (upper-lip-margin, mid-philtrum, upper-lip, subnasale) to the brow; the normal of the Frankfurt horizontal's
// stand-in through the arch roots and the infraorbital rims (supraglenoid or root-of-zygoma, suborbital). Up is
// made orthogonal to left and anterior = left × up. Nothing without a bilateral pair or any rule's dowels.
std::optional<DowelOrientation> orientFromDowels(const DowelSet& dowels);

// orientFromDowels' frame (its rotation's rows: left, up, anterior; no translation), or nothing.
std::optional<AnatomicalFrame> anatomicalFrameFromDowels(const DowelSet& dowels);

}  // namespace likeness::forensic
