#pragma once
// Contacts of a block's step (docs/engine.md, "Contacts"): the ground law on
// every box vertex of every lane at once (block_contacts.cpp), and the
// sparse box-box contacts lane by lane (self_contacts.cpp).
#include "block_workspace.hpp"

namespace engine {

// Writes w.f_ground, w.implicit_body and w.ground_points from the persistent
// contact state; adds to count the vertices pressing on the ground, per lane.
// With only_slipped, redoes only the bodies marked in w.slipped (after a
// slip): the others' vertices have the same inputs, so the same results.
void blockGroundContacts(const Model& m, BlockWorkspace& w, lanes::Lanes& count, bool only_slipped = false);

// What blockFinishGroundContacts found wrong, per lane: a sticking vertex
// beyond the friction cone (it slides: the implicit terms change; with it,
// under the implicit sliding law, a sliding vertex left pulling), a sliding
// vertex whose friction used a normal force the step did not give it (its
// forces alone change), a free vertex in the ground that the new velocity
// keeps in it (it touches: the implicit terms change). Each marks its body
// in w.slipped.
struct GroundCorrections {
  lanes::Mask slips = lanes::Mask(false), normals = lanes::Mask(false), landings = lanes::Mask(false);
};

// After an ABA: the vertices' actual forces; sticking vertices beyond the
// friction cone are marked must_slide, and sliding ones take this step's
// normal force for their friction, once (Options::sliding_friction_this_step),
// or lose their friction where the solve left that force pulling
// (Options::sliding_friction_implicit: counted as slips).
// With commit, writes the persistent state the next step starts from.
GroundCorrections blockFinishGroundContacts(const Model& m, BlockWorkspace& w, bool commit);

// Box-box contacts of the lanes in `live`, added to f_other; their number per
// lane into w.contacts.
void blockSelfContacts(const Model& m, BlockWorkspace& w, const bool live[], ApartVector<lanes::V6>& f_other);

// After an ABA: tops up short box-box impulses (into f_other). Returns the
// lanes that needed it.
lanes::Mask blockCorrectSelfContacts(const Model& m, BlockWorkspace& w, const bool live[],
                                     ApartVector<lanes::V6>& f_other);

}  // namespace engine
