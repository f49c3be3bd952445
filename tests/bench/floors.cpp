#include "floors.h"

#include <malloc.h>

namespace somod::bench {

std::size_t heapBytesInUse()
{
    const auto info = mallinfo2();
    return info.uordblks + info.hblkhd;
}

}  // namespace somod::bench
