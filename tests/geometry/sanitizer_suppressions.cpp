// Under the sanitizers (the asan preset): Coin keeps instances of its type system's fields for
// the life of the process, and Assimp 5.2's STL reader leaks what it allocated when it throws on
// a malformed file. Those are the libraries', not ours, so LeakSanitizer is told to leave leaks
// allocated inside them unreported; everything else is still reported.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() { return "leak:libCoin.so\nleak:libassimp.so\n"; }
