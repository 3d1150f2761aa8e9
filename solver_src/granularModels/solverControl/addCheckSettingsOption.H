// The -checkSettings option of a solver whose steady algorithm is a
// runtime-selectable family (runAlgorithm.H); include before setRootCase
argList::addBoolOption
(
    "checkSettings",
    "Check the algorithm's settings without solving (exit code 2 on"
    " bad input)"
);
