// Linked into every executable of the ASan build (bdpgo_configure_target): the leaks of the
// libraries we call that LeakSanitizer is to pass over, so that it reports ours alone.
//
// Scotch 7.0.3's k-way FM refinement (kgraphMapFm) parses a strategy string of its own and, on
// some graphs, never frees it: 104 bytes per refinement, found by feeding `bdpgo partition` a
// scenario whose graph had fallen apart. Scotch is built without frame pointers, so the leak's
// stack ends in its strategy parser, and that is what is matched; the strategies bdpgo parses
// itself are freed beside where they are parsed (partition/scotch_backend.cpp).
extern "C" const char* __lsan_default_suppressions() {  // NOLINT: the sanitizer's name
  return "leak:scotchyyparse\n";
}
