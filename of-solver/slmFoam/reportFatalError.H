// A fatal error in a coupled run: tell the driver (best effort), then exit
{
    // errText: the error's message, set by the catch block
    const std::string& text = errText;
    const std::string msg
    (
        "slmFoam rank " + std::to_string(Pstream::myProcNo()) + ": "
      + (text.empty() ? std::string("fatal error") : text)
    );

    Perr<< nl << "--> FOAM FATAL ERROR (coupled run)" << nl
        << msg.c_str() << nl << endl;

    coupling.sendError(msg);

    if (Pstream::parRun())
    {
        Pstream::exit(1);
    }
    std::exit(1);
}
