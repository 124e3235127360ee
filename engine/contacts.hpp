#pragma once
// Contact forces (docs/engine.md, "Contacts").
#include "workspace.hpp"

namespace engine {

// Box vertices against the ground plane, before the ABA: a penalty
// spring-damper along the normal and Coulomb friction, either sticking (a
// spring-damper to an anchor point) or sliding (mu times the last step's
// normal force, against the slip). Normal and sticking laws are implicit:
// their h c + h^2 k goes into ws.implicit_body. Writes ws.f_ground (which the
// caller adds to f_ext) and ws.ground_points; the persistent contact state is
// only read. Returns how many vertices press on the ground.
int applyGroundContacts(const Model& m, Workspace& ws);

// After the ABA: each touching vertex's actual normal and friction force
// (explicit part plus the implicit response). Returns how many sticking
// vertices needed more than mu times their normal force: those are marked
// must_slide, for a second pass of applyGroundContacts and the ABA. With
// commit, writes the persistent state (anchors, modes, normal forces) that
// the next step starts from.
int finishGroundContacts(const Model& m, Workspace& ws, bool commit);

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
