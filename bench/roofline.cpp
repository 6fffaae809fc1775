// placeholder replaced by the fluid work
