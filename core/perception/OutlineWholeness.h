#pragma once
// Whether a blob's outline is the target's own all round: nothing beside it hides a part of it.
// The area ratio cannot tell: the reference area follows slow changes of the visible size, so a
// target sliding under an occluder keeps a ratio near 1 while its outline is cut, and the cut
// outline's axis turns as the cut moves. Beside a whole outline lie only background (farther or
// at the target's height, or plain without depth) and twins at its height. Beside a cut one lies
// a nearer surface (the occluder), textured pixels without depth (the target going on where the
// right camera cannot see it, as PartialViewLocator reads them), or the image border.

#include "core/perception/PartialViewLocator.h"

#include <algorithm>

namespace vgr {

// Pixels of each kind in the ring of `ringPx` around the blob (PartialViewInput's cloud,
// labels, left image and band).
struct OutlineSurroundings {
    int ringPx = 0;
    double blobAreaPx = 0.0;
    int nearerPx = 0;            // valid depth nearer than the band: an occluder
    int texturedNoDepthPx = 0;   // the target continuing out of depth's sight
    bool touchesBorder = false;  // the ring leaves the image
    // Hidden beside the outline: hiding pixels over 1.5 % of the blob's area (a cut 5 mm deep
    // along a whole side of a 100 mm target is 3 %). A whole target has a few dozen beside it
    // (0.1-0.2 % of its area), where the stereo edge leaves some of the print without depth; a
    // cut that small does not move the axis.
    bool whole() const {
        return !touchesBorder &&
               nearerPx + texturedNoDepthPx < std::max<double>(ringPx, 0.015 * blobAreaPx);
    }
};

OutlineSurroundings surroundingsOf(const PartialViewInput& input,
                                   const PartialViewSettings& settings, int ringPx);

}  // namespace vgr
