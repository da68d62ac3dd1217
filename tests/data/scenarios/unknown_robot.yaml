experiment: settle
robot: rx90_pg70
