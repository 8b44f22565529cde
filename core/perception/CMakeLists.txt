# Sources of core/perception, added to vgr::core.
