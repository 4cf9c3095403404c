# hamr_add_airframe() is defined here once the code generator lands
