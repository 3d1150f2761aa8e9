// The end of main for an `algorithm` (autoPtr of a channelAlgorithm or
// vesselAlgorithm): with -checkSettings (addCheckSettingsOption.H) only
// check its settings, else solve; return the exit code
if (args.found("checkSettings"))
{
    const int rc = algorithm->check();
    Info<< "Settings checked: " << (rc == 0 ? "usable" : "bad") << nl
        << "End\n" << endl;
    return rc;
}

const int rc = algorithm->solve();

Info<< "End\n" << endl;

return rc;
