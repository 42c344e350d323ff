// Puts LIGGGHTS' generic contact model, compiled with this package's cohesion models, into the
// pair and wall factories' fallback slot (register_generic.cpp). Must run after the LAMMPS
// object is built: its constructor registers the library's own fallback.
#ifndef WETGRAN_REGISTER_GENERIC_H
#define WETGRAN_REGISTER_GENERIC_H

namespace Wetgran {
void installGenericContactModel();
}

#endif
