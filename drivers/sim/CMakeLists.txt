# Sources of drivers/sim, added to vgr::drivers.
