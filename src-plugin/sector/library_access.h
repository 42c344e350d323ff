// Read access to a few non-public members of the packaged LIGGGHTS, without patching it.
//
// C++ checks access when a member is named, except in the arguments of an explicit template
// instantiation: `template struct Expose<Tag, &Class::member>;` may name a private member, and
// the friend function it defines hands out the member pointer. Each use is listed here, with
// why it is needed; tests/decks/test_sector.py pins the behaviour that depends on them.
#ifndef WETGRAN_SECTOR_LIBRARY_ACCESS_H
#define WETGRAN_SECTOR_LIBRARY_ACCESS_H

namespace Wetgran {
namespace LibraryAccess {

template <typename Tag, typename Tag::type Member>
struct Expose {
    friend typename Tag::type member(Tag) { return Member; }
};

// Declares a tag for member NAME of CLASS with pointer-to-member type TYPE CLASS::*.
#define WETGRAN_MEMBER_TAG(TAG, CLASS, TYPE, NAME)                    \
    struct TAG {                                                       \
        typedef TYPE CLASS::*type;                                     \
        friend type member(TAG);                                       \
    };                                                                 \
    template struct Expose<TAG, &CLASS::NAME>;

} // namespace LibraryAccess
} // namespace Wetgran

#endif
