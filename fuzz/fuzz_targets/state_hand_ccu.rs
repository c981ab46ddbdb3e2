#![no_main]
stamas_fuzz::target!(state, hand_ccu::HandCcu);
