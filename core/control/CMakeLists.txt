# Sources of core/control, added to vgr::core.
