#pragma once
// Box-box contact forces of one robot (docs/engine.md, "Contacts"); the
// ground contacts are block_contacts.hpp's.
#include "workspace.hpp"

namespace engine {

// Box-box contacts between the model's collision pairs, before the ABA: the
// impulse that would bring each point's separation speed to its target if
// the two bodies were free, plus Coulomb friction, added to f_ext. Returns
// the number of contact points (kept in ws.self_points).
int applySelfContacts(const Model& m, Workspace& ws);
// One pair of applySelfContacts (model.box_pairs[pair]), from the box centres
// in ws.box_centre and the two bodies' R, p, v; appends its points.
int addBoxPairContacts(const Model& m, Workspace& ws, int pair);

// After an ABA: tops up the normal impulse of every point whose separation
// speed falls short of its target in the robot's actual response. Returns
// how many points were topped up (then the ABA must run again).
int correctSelfContacts(const Model& m, Workspace& ws);

}  // namespace engine
