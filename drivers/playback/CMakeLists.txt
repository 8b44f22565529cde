# Sources of drivers/playback, added to vgr::drivers.
